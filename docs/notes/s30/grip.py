# Session 30 probe (docs/notes/learning-log-13.md). PYTHONPATH=build/python /usr/bin/python3 docs/notes/s30/grip.py TASK EPISODES
# per step of one planner episode: gripper action, closure, hand z
import sys, numpy as np, lwm
task, k = sys.argv[1], int(sys.argv[2])
env = lwm.make(task, terminate_on_success=True)
for i in range(k):
    tr = env.run_planner(seed=i)
    a = np.asarray(tr["actions"]); o = np.asarray(tr["obs"])
    print("episode", i, "len", len(a), "success", tr["episode_success"])
    if i == 0:
        for t in range(0, min(len(a), 120)):
            print(t, " ".join(f"{x:+.2f}" for x in a[t]), f"open {o[t][3]:.3f} z {o[t][2]:.3f} bz {o[t][6]:.3f}")
