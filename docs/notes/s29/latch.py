# Session 29 probe (docs/notes/learning-log-12.md): success of an exported policy with its gripper channel CH
# latched (closed above +0.5 until below -0.5) or made binary, at acting time only.
# PYTHONPATH=build/python /usr/bin/python3 docs/notes/s29/latch.py TASK RUN_SEED POLICY.pt EPISODES CH
import sys, numpy as np, lwm
task, run_seed, path, n, ch = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
env = lwm.make(task, terminate_on_success=True)
for mode in ["none", "latch0.5", "binary"]:
    pol = lwm.load_policy(path)
    ok, lens = 0, []
    for i in range(n):
        seed = lwm.episode_seed(run_seed, 2000000 + i)
        obs, _ = env.reset(options={"task_seed": seed}); pol.reset(seed)
        closed = False
        for t in range(env.horizon):
            a = pol(obs).copy()
            u = (a[ch] - pol.low[ch]) / (pol.high[ch] - pol.low[ch]) * 2 - 1
            if mode == "latch0.5":
                if u > 0.5: closed = True
                elif u < -0.5: closed = False
                u = 1.0 if closed else min(u, 0.5) if u > -0.5 else -1.0
            elif mode == "binary":
                u = 1.0 if u > 0 else -1.0
            a[ch] = pol.low[ch] + (u + 1) * (pol.high[ch] - pol.low[ch]) / 2
            obs, r, term, trunc, info = env.step(a)
            if info.get("success", 0) or term or trunc: break
        ok += bool(info.get("success", 0)); lens.append(t + 1)
    print(f"{task} seed {run_seed} {mode}: {ok}/{n}, mean length {np.mean(lens):.1f}", flush=True)
