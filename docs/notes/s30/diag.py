# Session 30 probe (docs/notes/learning-log-13.md): per evaluation start: success, the object's highest z, the closest tcp-object distance, final obj-goal distance
import sys, numpy as np, lwm
task, run_seed, n, path = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
env = lwm.make(task, terminate_on_success=True); pol = lwm.load_policy(path)
for i in range(n):
    seed = lwm.episode_seed(run_seed, 2000000 + i)
    obs, _ = env.reset(options={"task_seed": seed}); pol.reset(seed)
    s0 = env.state(); z0 = s0["obj"][2]; zmax = z0; dmin = 9; gmax = 0
    for t in range(env.horizon):
        obs, r, term, trunc, info = env.step(pol(obs))
        s = env.state(); zmax = max(zmax, s["obj"][2]); dmin = min(dmin, np.linalg.norm(np.subtract(s["ee"], s["obj"])))
        gmax = max(gmax, s["gripper"])
        if info.get("success", 0) or term or trunc: break
    print(i, "ok" if info.get("success", 0) else "--", t + 1, f"lift {zmax - z0:.3f} dmin {dmin:.3f} gmax {gmax:.2f} final obj-goal {np.linalg.norm(np.subtract(s['obj'], s['goal'])):.3f} ee {np.round(s['ee'],2)}")
