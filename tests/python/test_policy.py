"""The learner's exported policy.pt loads in torch (Debian's python3-torch) and acts as the C++
actor did: lwm.load_policy on the observations of the learner's own traced episodes gives the
actions the C++ actor chose there (result.json's learning.traces) to <= 1e-5."""
import numpy as np
import pytest
import torch  # noqa: F401  (python3-torch: tools/install-deps)

import lwm

# Short runs: few demonstrations, a small budget and small networks; traced episodes run to the
# horizon (terminate_on_success false), so every trace has its full length of observations.
COMMON = {"run.episodes": 3, "run.budget": 400,
          "learner": {"hidden": 32, "batch": 32, "bc_epochs": 30, "eval_every": 0, "eval_episodes": 1,
                      "trace_episodes": 2, "checkpoint_every": 0, "terminate_on_success": False}}
CONFIGS = {
    # the paper's method: the actor alone
    "lwm-dpo": ("lwm-dpo", {"learning_starts": 100}),
    # IBRL's choice with the expert and critics, held channels, the previous action and the time
    "lwm-dpo-plus-inputs": ("lwm-dpo-plus", {"noisy_demos": 2, "critic_warmup_steps": 20, "select_episodes": 0,
                                             "prev_action_input": True, "time_input": True}),
}



@pytest.mark.parametrize("config", sorted(CONFIGS))
def test_exported_policy_matches_the_cxx_actor(config, tmp_path):
    pipeline, learner = CONFIGS[config]
    over = {k: v for k, v in COMMON.items() if k != "learner"}
    over["learner"] = {**COMMON["learner"], **learner}
    try:
        r = lwm.run("metaworld/reach", pipeline=pipeline, seed=0, out=tmp_path, overrides=over)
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
    compared, worst = 0, 0.0
    for trace in r["learning"]["traces"]:
        obs, _ = env.reset(options={"task_seed": trace["seed"]})
        policy.reset()
        assert np.array_equal(env.state()["ee"], trace["path"][0])
        for t, cxx_action in enumerate(trace["actions"]):
            worst = max(worst, float(np.abs(policy(obs) - np.asarray(cxx_action)).max()))
            compared += 1
            obs, *_ = env.step(cxx_action)  # stay on the C++ actor's own episode
            assert np.array_equal(env.state()["ee"], trace["path"][t + 1])
    assert compared >= 100
    assert worst <= 1e-5, worst


def test_load_policy_refuses_other_files(tmp_path):
    torch.save({"format": "something"}, tmp_path / "x.pt")
    with pytest.raises(ValueError, match="not an lwm policy"):
        lwm.load_policy(tmp_path / "x.pt")
    (tmp_path / "y.pt").write_bytes(b"not a torch file")
    with pytest.raises(ValueError, match="not a torch file"):
        lwm.load_policy(tmp_path / "y.pt")
