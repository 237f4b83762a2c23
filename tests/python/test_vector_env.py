"""lwm.VectorEnv: n copies in C++ threads agree with n single environments, with same-step
autoreset and the final observation in info."""
import numpy as np
import pytest

import lwm
from conftest import random_actions


# spin_us 0: idle threads sleep at once, so every step wakes them (the other path of WorkerPool).
@pytest.mark.parametrize("task,n,spin_us", [("metaworld/reach", 3, 500), ("metaworld/reach", 3, 0), ("maze/paper", 2, 500)])
def test_vector_env_agrees_with_single_envs(task, n, spin_us):
    vec = lwm.VectorEnv(task, n, seed=20, terminate_on_success=True, spin_us=spin_us)
    singles = [lwm.make(task, seed=20 + i, terminate_on_success=True) for i in range(n)]
    assert vec.num_envs == n and vec.single_action_space.shape == singles[0].action_space.shape
    obs, info = vec.reset()
    assert obs.shape == (n, singles[0].observation_space.shape[0])
    for i, e in enumerate(singles):
        o, inf = e.reset()
        assert np.array_equal(obs[i], o) and info["episode_seed"][i] == inf["episode_seed"]
    steps = 2 * singles[0].horizon + 5  # past at least one truncation in every copy
    acts = random_actions(singles[0], steps * n, seed=5).reshape(steps, n, -1)
    ended = 0
    for t in range(steps):
        obs, rew, term, trunc, info = vec.step(acts[t])
        assert obs.shape[0] == rew.shape[0] == term.shape[0] == trunc.shape[0] == n
        for i, e in enumerate(singles):
            o, r, te, tr, inf = e.step(acts[t, i])
            assert rew[i] == r and term[i] == te and trunc[i] == tr and info["success"][i] == inf["success"]
            for k, v in inf.items():
                if k not in ("success", "physics_fault"):
                    assert info[k][i] == v, k
            if te or tr:
                ended += 1
                assert info["_final_observation"][i]
                assert np.array_equal(info["final_observation"][i], o)
                o, inf = e.reset()
                assert info["episode_seed"][i] == inf["episode_seed"]
            elif "_final_observation" in info:
                assert not info["_final_observation"][i] and info["final_observation"][i] is None
            assert np.array_equal(obs[i], o), (t, i)
    assert ended >= n


def test_vector_env_reset_seeds_each_copy_as_gymnasium_does():
    vec = lwm.VectorEnv("metaworld/reach", 2)
    obs, info = vec.reset(seed=7)
    for i in range(2):
        o, inf = lwm.make("metaworld/reach").reset(seed=7 + i)
        assert np.array_equal(obs[i], o) and info["episode_seed"][i] == inf["episode_seed"]


def test_vector_env_bad_input():
    vec = lwm.VectorEnv("metaworld/reach", 2, seed=0)
    vec.reset()
    a = np.zeros((2, vec.single_action_space.shape[0]))
    with pytest.raises(ValueError, match="shape"):
        vec.step(a[:1])
    with pytest.raises(ValueError, match="shape"):
        vec.step(np.zeros((2, a.shape[1] + 1)))
    with pytest.raises(ValueError, match="two-dimensional"):
        vec.step(a[0])
    a[1, 0] = np.nan
    with pytest.raises(ValueError, match=r"actions\[1\].*nan"):
        vec.step(a)
    with pytest.raises(ValueError, match="at least one"):
        lwm.VectorEnv("metaworld/reach", 0)
    with pytest.raises(ValueError, match="spin_us"):
        lwm.VectorEnv("metaworld/reach", 2, spin_us=-1)
    with pytest.raises(ValueError, match="family/task"):
        lwm.VectorEnv("reach", 2)
