# Session 30 probe (docs/notes/learning-log-13.md): success of exported policies on N evaluation starts: evalpol.py TASK RUN_SEED N POLICY.pt...
import sys, numpy as np, lwm
task, run_seed, n = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
env = lwm.make(task, terminate_on_success=True)
for path in sys.argv[4:]:
    pol = lwm.load_policy(path); ok, lens = 0, []
    for i in range(n):
        seed = lwm.episode_seed(run_seed, 2000000 + i)
        obs, _ = env.reset(options={"task_seed": seed}); pol.reset(seed)
        for t in range(env.horizon):
            obs, r, term, trunc, info = env.step(pol(obs))
            if info.get("success", 0) or term or trunc: break
        ok += bool(info.get("success", 0)); lens.append(t + 1)
    print(f"{task} s{run_seed} {path}: {ok}/{n}, mean length {np.mean(lens):.1f}", flush=True)
