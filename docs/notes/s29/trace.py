# Session 29 probe (docs/notes/learning-log-12.md): hand minus object and gripper opening, every third step,
# of an exported policy and of the planner from the same evaluation start.
# PYTHONPATH=build/python /usr/bin/python3 docs/notes/s29/trace.py TASK RUN_SEED POLICY.pt EPISODE
import sys, numpy as np, lwm
task, run_seed, path, i = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4])
pol = lwm.load_policy(path)
env = lwm.make(task, terminate_on_success=True)
seed = lwm.episode_seed(run_seed, 2000000 + i)
obs, _ = env.reset(options={"task_seed": seed}); pol.reset(seed)
P = []
for t in range(80):
    P.append(obs.copy())
    obs, r, term, trunc, info = env.step(pol(obs))
    if info.get("success", 0) or term or trunc: break
env2 = lwm.make(task, terminate_on_success=True)
obs2, _ = env2.reset(options={"task_seed": seed})
Q = [obs2.copy()]
for t in range(80):
    obs2, r, term, trunc, info = env2.step(env2.planner_action())
    Q.append(obs2.copy())
    if info.get("success", 0) or term or trunc: break
print("step | policy: hand-ball dx dy dz grip | planner: hand-ball dx dy dz grip")
for t in range(0, min(len(P), 80), 3):
    p = P[t]; q = Q[min(t, len(Q)-1)]
    f = lambda o: f"{o[0]-o[4]:+.3f} {o[1]-o[5]:+.3f} {o[2]-o[6]:+.3f} {o[3]:.2f} ball {o[4]:+.3f},{o[5]:.3f},{o[6]:.3f}"
    print(f"{t:3d} | {f(p)} | {f(q)}")
