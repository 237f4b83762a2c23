"""The Gymnasium rules of lwm.Env: signatures and types, seeding, spaces, truncation, errors."""
import numpy as np
import pytest

import lwm
from conftest import random_actions

FAMILIES = ("metaworld", "robosuite", "kitchen", "maze")


def test_tasks_cover_every_family_and_the_dynamic_variants():
    names = lwm.tasks()
    for f in FAMILIES:
        assert any(n.startswith(f + "/") for n in names), f
    assert "metaworld/reach" in names
    assert "metaworld/reach-dynamic" in names and "maze/paper-dynamic" in names
    assert lwm.gym_id("metaworld/reach") == "lwm/metaworld-reach-v0"


def test_reset_and_step_signatures_and_types():
    env = lwm.make("metaworld/reach", seed=0)
    out = env.reset(seed=0)
    assert isinstance(out, tuple) and len(out) == 2
    obs, info = out
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64 and obs.shape == env.observation_space.shape
    assert isinstance(info, dict) and isinstance(info["episode_seed"], int)
    step = env.step(env.action_space.sample())
    assert isinstance(step, tuple) and len(step) == 5
    obs, reward, terminated, truncated, info = step
    assert obs.shape == env.observation_space.shape and obs.dtype == np.float64
    assert isinstance(reward, float)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info["success"], bool)
    # the task's own info keys come through (metaworld/reach reports its distance to the goal)
    assert len(set(info) - {"success", "physics_fault"}) > 0
    assert all(isinstance(v, (bool, float)) for v in info.values())


def test_same_seed_and_actions_give_bit_identical_trajectories():
    acts = random_actions(lwm.make("metaworld/push"), 120, seed=7)

    def trajectory(seed):
        env = lwm.make("metaworld/push", seed=seed)
        obs, _ = env.reset()
        out = [obs]
        for a in acts:
            obs, r, term, trunc, info = env.step(a)
            out.append(obs)
            out.append(np.array([r, term, trunc] + [float(v) for _, v in sorted(info.items())]))
            if term or trunc:
                break
        return np.concatenate(out)

    a, b = trajectory(11), trajectory(11)
    assert a.tobytes() == b.tobytes()
    assert trajectory(12).tobytes() != a.tobytes()


def test_reset_seed_restarts_the_episode_seed_sequence_of_the_cli():
    env = lwm.make("metaworld/reach", seed=3)
    seeds = [env.reset()[1]["episode_seed"] for _ in range(3)]
    assert seeds == [lwm.episode_seed(3, k) for k in range(3)]
    assert env.reset(seed=3)[1]["episode_seed"] == lwm.episode_seed(3, 0)
    obs_a, _ = env.reset(seed=5)
    obs_b, info = env.reset(options={"task_seed": lwm.episode_seed(5, 0)})
    assert info["episode_seed"] == lwm.episode_seed(5, 0) and np.array_equal(obs_a, obs_b)


@pytest.mark.parametrize("name", lwm.tasks())
def test_spaces_match_the_observations(name):
    env = lwm.make(name, seed=1)
    obs_space, act_space = env.observation_space, env.action_space
    assert act_space.shape == (len(env.task_spec["action_low"]),)
    assert np.all(act_space.low < act_space.high)
    obs, _ = env.reset()
    assert obs.shape == obs_space.shape and obs_space.contains(obs), (obs, obs_space)
    for a in random_actions(env, 15, seed=2):
        assert act_space.contains(a)
        obs, _, term, trunc, _ = env.step(a)
        assert obs_space.contains(obs), name
        if term or trunc:
            break
    act_space.seed(4)
    for _ in range(5):
        assert act_space.contains(act_space.sample())


def test_truncation_at_the_horizon():
    env = lwm.make("metaworld/reach", seed=0)
    env.reset()
    zero = np.zeros(env.action_space.shape)
    for t in range(1, env.horizon + 1):
        _, _, term, trunc, _ = env.step(zero)
        assert not term
        assert trunc == (t == env.horizon), t
    assert env.elapsed == env.horizon
    with pytest.raises(RuntimeError, match="reset"):
        env.step(zero)


def test_terminate_on_success_ends_the_episode_at_the_first_success():
    env = lwm.make("metaworld/reach", seed=0, terminate_on_success=True)
    env.reset()
    for _ in range(env.horizon):
        _, _, term, trunc, info = env.step(env.planner_action())
        if info["success"]:
            assert term
            break
        assert not term
    else:
        pytest.fail("the planner did not succeed on metaworld/reach")


def test_bad_actions_are_value_errors():
    env = lwm.make("metaworld/reach", seed=0)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(4))
    env.reset()
    n = env.action_space.shape[0]
    for bad, text in [(np.zeros(n + 1), "takes"), (np.zeros(n - 1), "takes"), (np.zeros((1, n)), "one-dimensional"),
                      ([0.0] * (n - 1) + [np.nan], "nan"), ([np.inf] + [0.0] * (n - 1), "infinite"),
                      (["a"] * n, "numbers"), (None, "None"), ("up", "numbers"), (3.0, "one-dimensional")]:
        with pytest.raises(ValueError, match=text):
            env.step(bad)
    # the episode goes on after a refused action
    assert env.elapsed == 0
    env.step(np.zeros(n))
    assert env.elapsed == 1
    # a list of numbers and an integer array are actions too
    env.step([0.0] * n)
    env.step(np.zeros(n, dtype=np.int32))


def test_bad_names_seeds_and_options_are_value_errors():
    with pytest.raises(ValueError, match="no family plugin|metaworld"):
        lwm.make("metawrld/reach")
    with pytest.raises(ValueError, match="reach"):
        lwm.make("metaworld/reech")
    with pytest.raises(ValueError, match="family/task"):
        lwm.make("reach")
    with pytest.raises(ValueError, match="seed"):
        lwm.make("metaworld/reach", seed=-1)
    env = lwm.make("metaworld/reach")
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=2 ** 64)
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed="one")
    with pytest.raises(ValueError, match="unknown reset options"):
        env.reset(options={"task-seed": 1})
    with pytest.raises(ValueError, match="not_an_option"):
        lwm.make("metaworld/reach", not_an_option=1)


def test_lwm_box_without_gymnasium():
    b = lwm.Box([-1.0, 0.0, -np.inf], [1.0, np.inf, np.inf], seed=0)
    assert b.shape == (3,) and b.dtype == np.float64
    xs = [b.sample() for _ in range(200)]
    assert all(b.contains(x) for x in xs)
    assert not b.contains(np.array([2.0, 0.0, 0.0])) and not b.contains(np.zeros(2))
    with pytest.raises(ValueError):
        lwm.Box([1.0], [0.0])
