"""The learner's exported policy.pt loads in torch (Debian's python3-torch) and acts as the C++
actor does: lwm.load_policy along the learner's own traced episodes gives the actions the
trained agent chose there (result.json's learning.traces, 4 decimals), and on each of those
inputs the C++ actor's action to <= 1e-5."""
import io
import os
import subprocess

import numpy as np
import pytest
import torch  # noqa: F401  (python3-torch: tools/install-deps)

import lwm

# Short runs: few demonstrations, a small budget and small networks; traced episodes run to the
# horizon (terminate_on_success false), so every trace has its full length of observations.
COMMON = {"run.episodes": 3, "run.budget": 400,
          "learner": {"hidden": 32, "batch": 32, "bc_epochs": 30, "eval_every": 0, "eval_episodes": 1,
                      "trace_episodes": 2, "checkpoint_every": 0, "terminate_on_success": False}}
RECORDED = 0.5e-4 + 1e-5  # result files keep 4 decimals of actions and paths (engine/src/run_report.cpp)
CONFIGS = {
    # the paper's method: the actor alone
    "lwm-dpo": ("lwm-dpo", {"learning_starts": 100}),
    # IBRL's choice with the expert and critics, held channels, the previous action and the time
    "lwm-dpo-plus-inputs": ("lwm-dpo-plus", {"noisy_demos": 2, "critic_warmup_steps": 20, "select_episodes": 0,
                                             "prev_action_input": True, "time_input": True, "expert_chunk": 1}),
    # an ensemble expert of three networks (expert_ensemble), the actor fitted to it
    "lwm-dpo-plus-ensemble": ("lwm-dpo-plus", {"noisy_demos": 2, "critic_warmup_steps": 20, "select_episodes": 0,
                                               "expert_ensemble": 3, "expert_chunk": 1}),
    # an expert of 4-action chunks (expert_chunk): IBRL's proposals come from its temporal ensemble
    "lwm-dpo-plus-chunk": ("lwm-dpo-plus", {"noisy_demos": 2, "critic_warmup_steps": 20, "select_episodes": 0,
                                            "expert_chunk": 4}),
}


def cxx_actions(policy_file, inputs, tmp_path):
    """The C++ actor's actions for rows of network inputs: the learner's own Agent, loaded from
    the file by tests/python/policy_probe.cpp."""
    probe = os.environ.get("LWM_POLICY_PROBE")
    if not probe:
        pytest.skip("LWM_POLICY_PROBE is not set (ctest sets it: tests/CMakeLists.txt)")
    rows = tmp_path / "inputs.txt"
    np.savetxt(rows, inputs, fmt="%.17g")
    out = subprocess.run([probe, str(policy_file), str(rows)], check=True, capture_output=True, text=True).stdout
    return np.loadtxt(io.StringIO(out), ndmin=2)


@pytest.mark.parametrize("config", sorted(CONFIGS))
def test_exported_policy_matches_the_cxx_actor(config, tmp_path):
    pipeline, learner = CONFIGS[config]
    over = {k: v for k, v in COMMON.items() if k != "learner"}
    over["learner"] = {**COMMON["learner"], **learner}
    try:
        r = lwm.run("metaworld/reach", pipeline=pipeline, seed=0, out=tmp_path / "run", overrides=over)
    except ValueError as e:
        if "learner" in str(e) and "sac_dpo" in str(e):
            pytest.skip("the learner plugin is not built (no libtorch)")
        raise
    assert r["learning"]["ok"], r["learning"]["error"]
    policy = lwm.load_policy(r["learning"]["policy_file"])
    env = lwm.make("metaworld/reach")
    assert policy.obs_dim == env.observation_space.shape[0]
    if config == "lwm-dpo-plus-inputs":
        assert policy.ibrl and policy.prev_action_input and policy.time_input
        assert policy.horizon == env.horizon and policy.held_channels  # reach never moves its gripper
    # The policy in an episode from each traced start: its actions are the trained C++ agent's as
    # result.json records them (to the file's 4 decimals), its path the traced one.
    inputs, actions = [], []
    for trace in r["learning"]["traces"]:
        obs, _ = env.reset(options={"task_seed": trace["seed"]})
        policy.reset()
        for t, recorded in enumerate(trace["actions"]):
            a = policy(obs)
            inputs.append(policy.last_input)
            actions.append(a)
            assert np.abs(a - np.asarray(recorded)).max() <= RECORDED, (t, a, recorded)
            obs, *_ = env.step(a)
            assert np.abs(env.state()["ee"] - np.asarray(trace["path"][t + 1])).max() <= RECORDED
    assert len(inputs) >= 100
    # ... and on every one of those inputs the C++ actor's action to <= 1e-5.
    cxx = cxx_actions(r["learning"]["policy_file"], np.array(inputs), tmp_path)
    assert cxx.shape == (len(inputs), env.action_space.shape[0])
    if policy.expert_chunk == 1:  # a chunked expert acts with its episode's memory: the traces above check it
        assert np.abs(np.array(actions) - cxx).max() <= 1e-5
    # batched inputs give the same actions
    assert np.abs(policy.to_box(policy.act(np.array(inputs))) - cxx).max() <= 1e-5
    if config == "lwm-dpo-plus-ensemble":
        # The ensemble expert alone as the policy (the file the final choice writes when it keeps
        # the expert): Python and C++ agree on the moment-matched Gaussian's mean action.
        d = torch.load(r["learning"]["policy_file"], map_location="cpu")
        assert len(d["expert_ensemble"]) == 2
        alone = {k: v for k, v in d.items() if not k.startswith(("expert", "critic", "select"))}
        alone.update(state_dict=d["expert_state_dict"], ensemble=d["expert_ensemble"],
                     log_std_min=d["expert_log_std_min"])
        expert = lwm.Policy(alone)
        f = tmp_path / "expert.pt"
        torch.save(alone, f)
        x = np.array(inputs)
        assert np.abs(expert.to_box(expert.act(x)) - cxx_actions(f, x, tmp_path)).max() <= 1e-5
    if config == "lwm-dpo-plus-chunk":
        # The chunked expert alone as the policy: its first action agrees with C++'s, and in an
        # episode it acts with the mean of its last 4 predictions.
        d = torch.load(r["learning"]["policy_file"], map_location="cpu")
        assert d["expert_chunk"] == 4 and policy.expert_chunk == 4
        alone = {k: v for k, v in d.items() if not k.startswith(("expert", "critic", "select"))}
        alone.update(state_dict=d["expert_state_dict"], chunk=4, log_std_min=d["expert_log_std_min"])
        expert = lwm.Policy(alone)
        f = tmp_path / "expert.pt"
        torch.save(alone, f)
        x = np.array(inputs)
        assert np.abs(expert.to_box(expert.act(x)) - cxx_actions(f, x, tmp_path)).max() <= 1e-5
        expert.reset()
        first = [expert.act(x[t], t) for t in range(3)]
        with torch.no_grad():
            z = [(torch.as_tensor(x[t], dtype=torch.float32) - expert.obs_mean) * expert.obs_scale for t in range(3)]
            raw = [torch.tanh(expert.actor(z[t])[0]).reshape(4, -1).double().numpy() for t in range(3)]
        want = (raw[0][2] + raw[1][1] + raw[2][0]) / 3
        held = expert.held_channels
        free = [k for k in range(len(want)) if k not in held]
        assert np.abs(first[2][free] - want[free]).max() <= 1e-5


def test_load_policy_refuses_other_files(tmp_path):
    torch.save({"format": "something"}, tmp_path / "x.pt")
    with pytest.raises(ValueError, match="not an lwm policy"):
        lwm.load_policy(tmp_path / "x.pt")
    (tmp_path / "y.pt").write_bytes(b"not a torch file")
    with pytest.raises(ValueError, match="not a torch file"):
        lwm.load_policy(tmp_path / "y.pt")


def test_a_policy_exported_to_sample_draws_around_its_mean_action(tmp_path):
    """act_mode sample: the file says "sample"; the Policy then draws tanh(mu + sigma * eps), whose
    pre-tanh draws centre on the deterministic policy's, repeatably from a seed."""
    over = {k: v for k, v in COMMON.items() if k != "learner"}
    over["learner"] = {**COMMON["learner"], "learning_starts": 100, "act_mode": "sample"}
    try:
        r = lwm.run("metaworld/reach", pipeline="lwm-dpo", seed=0, out=tmp_path / "run", overrides=over)
    except ValueError as e:
        if "learner" in str(e) and "sac_dpo" in str(e):
            pytest.skip("the learner plugin is not built (no libtorch)")
        raise
    assert r["learning"]["ok"], r["learning"]["error"]
    d = torch.load(r["learning"]["policy_file"], map_location="cpu")
    assert d["sample"] is True
    sampled = lwm.Policy(d, seed=3)
    mean = lwm.Policy({k: v for k, v in d.items() if k != "sample"})
    assert sampled.sample and not mean.sample
    env = lwm.make("metaworld/reach")
    obs, _ = env.reset(options={"task_seed": 5})
    x = np.tile(mean.inputs(obs), (4000, 1))
    draws = sampled.act(x)
    assert draws.std(axis=0).min() > 0.01  # they vary
    u, mu = np.arctanh(np.clip(draws, -0.999999, 0.999999)), np.arctanh(mean.act(x[:1])[0])
    assert np.abs(np.median(u, axis=0) - mu).max() < 0.1
    spread = u.std(axis=0)
    assert (spread > np.exp(sampled.log_std_min) * 0.8).all() and (spread < np.exp(sampled.log_std_max) * 1.2).all()
    sampled.reset(seed=3)
    first = sampled.act(x[:5])
    sampled.reset(seed=3)
    assert np.array_equal(first, sampled.act(x[:5]))
