# Session 29 probe (docs/notes/learning-log-12.md): success of an exported policy with other temporal-ensemble weights.
# PYTHONPATH=build/python /usr/bin/python3 docs/notes/s29/weights.py TASK RUN_SEED POLICY.pt EPISODES
import sys, math, numpy as np, torch, lwm
import lwm.policy as P
task, run_seed, path, n = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4])
def make_next(tau):
    def next(self, t, prediction):
        self.made = [(s, p) for s, p in self.made if s > t - self.chunk] + [(t, prediction)]
        total = torch.zeros(prediction.shape[1], dtype=prediction.dtype); wsum = 0.0
        for s, p in self.made:
            age = t - s
            w = 1.0 if tau is None else (math.exp(-age / tau) if tau > 0 else (1.0 if age == 0 else 0.0))
            total = total + w * p[t - s]; wsum += w
        return total / wsum
    return next
env = lwm.make(task, terminate_on_success=True)
for tau in [None, 8.0, 4.0, 2.0, 0.0]:
    P._ChunkMemory.next = make_next(tau)
    pol = lwm.load_policy(path)
    ok, lens = 0, []
    for i in range(n):
        seed = lwm.episode_seed(run_seed, 2000000 + i)
        obs, _ = env.reset(options={"task_seed": seed}); pol.reset(seed)
        for t in range(env.horizon):
            obs, r, term, trunc, info = env.step(pol(obs))
            if info.get("success", 0) or term or trunc: break
        s = bool(info.get("success", 0)); ok += s; lens.append(t + 1)
    print(f"{task} seed {run_seed} tau {tau}: {ok}/{n} success, mean length {np.mean(lens):.1f}", flush=True)
