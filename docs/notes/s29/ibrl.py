# Session 29 probe (docs/notes/learning-log-12.md): per step of one evaluation episode, the IBRL actor's, the
# chunked expert's first and the executed action's gripper and z channels (normalised, +1 closes / rises).
# PYTHONPATH=build/python /usr/bin/python3 docs/notes/s29/ibrl.py TASK RUN_SEED POLICY.pt EPISODE
import sys, numpy as np, torch, lwm
task, run_seed, path, i = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4])
pol = lwm.load_policy(path)
env = lwm.make(task, terminate_on_success=True)
seed = lwm.episode_seed(run_seed, 2000000 + i)
obs, _ = env.reset(options={"task_seed": seed}); pol.reset(seed)
print("sample", pol.sample, "ibrl", pol.ibrl, "chunk", pol.chunk, pol.expert_chunk)
for t in range(45):
    x = pol.inputs(obs, pol._prev, pol._elapsed)
    with torch.no_grad():
        z = (torch.as_tensor(np.asarray(x), dtype=torch.float32) - pol.obs_mean) * pol.obs_scale
        mu, ls = pol.actor(z)
        a_actor = torch.tanh(mu).numpy()
        e_first = torch.tanh(pol.expert(z)[0][..., :pol.act_dim]).numpy()
    act = pol(obs)
    norm = (act - pol.low) / (pol.high - pol.low) * 2 - 1
    if 12 <= t <= 40:
        print(f"{t:2d} hand-ball dz {obs[2]-obs[6]:+.3f} open {obs[3]:.2f} | actor grip {a_actor[3]:+.2f} dz {a_actor[2]:+.2f} | expert grip {e_first[3]:+.2f} dz {e_first[2]:+.2f} | executed grip {norm[3]:+.2f} dz {norm[2]:+.2f}")
    obs, r, term, trunc, info = env.step(act)
