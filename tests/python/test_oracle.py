"""The planner as an oracle: env.plan, env.planner_action and env.run_planner against the CLI's
planner episodes (the same seeds give the same episodes, bit for bit)."""
import numpy as np
import pytest

import lwm
from conftest import cli_run, random_actions

PATH_DIGITS = 0.5e-4 + 1e-12  # half the last digit result files keep of a path coordinate


@pytest.mark.parametrize("task", ["metaworld/reach", "metaworld/pick-place", "robosuite/lift", "maze/paper"])
def test_planner_action_reproduces_the_cli_planner_episodes(task, tmp_path):
    result = cli_run(task, "lwm", seed=4, episodes=2, out=tmp_path)
    env = lwm.make(task, seed=4)
    for rec in result["episodes"]:
        _, info = env.reset()
        assert info["episode_seed"] == rec["seed"]
        path, ret, success = [env.state()["ee"]], 0.0, False
        for _ in range(env.horizon):
            _, r, term, trunc, info = env.step(env.planner_action())
            path.append(env.state()["ee"])
            ret += r
            success = info["success"]
            if success or term or trunc:  # the CLI's pipelines end an episode at its first success
                break
        assert success == rec["success"]
        assert len(path) - 1 == rec["length"]
        assert ret == pytest.approx(rec["return"], rel=1e-12, abs=1e-9)
        # result files write paths to 0.1 mm (engine/src/run_report.cpp)
        assert np.abs(np.array(path) - np.array(rec["executed"])).max() <= PATH_DIGITS


def test_run_planner_gives_the_cli_transitions(tmp_path):
    result = cli_run("metaworld/push", "lwm", seed=2, episodes=1, out=tmp_path)
    rec = result["episodes"][0]
    env = lwm.make("metaworld/push")
    ep = env.run_planner(seed=2)
    n = len(ep["actions"])
    assert ep["episode_seed"] == rec["seed"] and n == rec["length"]
    assert ep["episode_success"] == rec["success"] and bool(ep["success"][-1]) == rec["success"]
    assert ep["obs"].shape == (n, env.observation_space.shape[0])
    assert np.array_equal(ep["obs"][1:], ep["next_obs"][:-1])
    assert float(ep["rewards"].sum()) == pytest.approx(rec["return"], rel=1e-12, abs=1e-9)
    assert np.abs(ep["planned"] - np.array(rec["planned"])).max() <= PATH_DIGITS
    # success ends the planner's episode and the transition is terminal, as in D_p
    assert ep["terminated"][-1] == rec["success"]
    # replaying the actions gives back the transitions
    obs, _ = env.reset(seed=2)
    for t in range(n):
        assert np.array_equal(obs, ep["obs"][t])
        obs, r, *_ = env.step(ep["actions"][t])
        assert r == ep["rewards"][t]


def test_plan_returns_waypoints_and_substates():
    env = lwm.make("metaworld/reach", seed=0)
    env.reset()
    p = env.plan()
    w, s = p["waypoints"], p["substates"]
    assert w.ndim == 2 and w.shape[1] == 10 and len(w) >= 1
    assert s.shape[1] == 10 and len(s) > len(w)
    assert "reference" in p["world_model"] and p["source"] and p["origin"]
    steps = np.linalg.norm(np.diff(s[:, :3], axis=0), axis=1)
    assert steps.max() <= 0.01 + 1e-9  # lwm.xml's upsample.max_step
    finer = env.plan(upsample={"max_step": 0.005})["substates"]
    assert len(finer) > len(s) and np.linalg.norm(np.diff(finer[:, :3], axis=0), axis=1).max() <= 0.005 + 1e-9
    assert np.allclose(finer[-1], s[-1])
    # it plans from the episode's initial state, however far the episode has gone
    env.step(np.ones(env.action_space.shape))
    assert np.array_equal(env.plan()["substates"], s)
    with pytest.raises(ValueError, match="max_stepp"):
        env.plan(upsample={"max_stepp": 0.1})
    with pytest.raises(ValueError, match="world_model"):
        env.plan(world_model="no-such-model")
    with pytest.raises(ValueError, match="unknown setting"):
        env.plan(upsampler={"max_step": 0.1})


def test_the_planner_follows_whoever_acts():
    """DAgger: the oracle's answer after k other actions does not depend on when it was first asked."""
    acts = random_actions(lwm.make("metaworld/reach"), 6, seed=3)
    late = lwm.make("metaworld/reach", seed=9)
    late.reset()
    for a in acts:
        late.step(a)
    early = lwm.make("metaworld/reach", seed=9)
    early.reset()
    first = early.planner_action()
    for a in acts:
        early.step(a)
    assert np.array_equal(late.planner_action(), early.planner_action())
    assert np.all(np.isfinite(first))
    # and it answers in the task's action space
    assert early.action_space.contains(np.clip(first, early.action_space.low, early.action_space.high))


def test_planner_errors():
    env = lwm.make("metaworld/reach")
    with pytest.raises(RuntimeError, match="reset"):
        env.planner_action()
    with pytest.raises(ValueError, match="pipelines"):
        env.set_planner(pipeline="no-such-pipeline")
    with pytest.raises(ValueError, match="planner stages"):
        env.set_planner(pipeline="sac")
        env.reset()
        env.planner_action()
    assert issubclass(lwm.PlannerError, RuntimeError)


def test_a_feedback_pipelines_planner_detours_as_the_cli_does(tmp_path):
    # set_planner("lwm-feedback"): the oracle checks, watches and replans as the CLI's episodes
    # do, so on a dynamic variant it goes round the panel that stops the plain planner.
    result = cli_run("metaworld/reach-dynamic", "lwm-feedback", seed=0, episodes=2, out=tmp_path)
    env = lwm.make("metaworld/reach-dynamic", seed=0)
    env.set_planner("lwm-feedback")
    for rec in result["episodes"]:
        assert rec["success"] and rec["replans_ok"] >= 1
        _, info = env.reset()
        assert info["episode_seed"] == rec["seed"]
        success, length = False, 0
        for _ in range(env.horizon):
            _, _, term, trunc, info = env.step(env.planner_action())
            length += 1
            success = info["success"]
            if success or term or trunc:
                break
        assert success and length == rec["length"]
    plain = lwm.make("metaworld/reach-dynamic")
    assert not plain.run_planner(seed=0)["episode_success"], "without feedback it runs into the panel"
