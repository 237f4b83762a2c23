"""pytest set-up for the lwm Python module: run from the build tree as ctest runs it
(tests/CMakeLists.txt: PYTHONPATH=build/python, LWM_BIN=build/bin)."""
import os
import subprocess

import numpy as np
import pytest

import lwm


@pytest.fixture
def rng():
    return np.random.default_rng(1234)


def random_actions(env, n, seed):
    """n actions drawn uniformly from env's action box."""
    r = np.random.default_rng(seed)
    lo, hi = env.action_space.low, env.action_space.high
    return r.uniform(lo, hi, size=(n, lo.shape[0]))


def cli_run(task, pipeline, seed, episodes, out, sets=()):
    """The CLI's unit (build/bin/lwm run) when LWM_BIN names the build's bin folder, else the
    same run through lwm.run. Returns the result dict."""
    bin_dir = os.environ.get("LWM_BIN")
    if bin_dir:
        cmd = [os.path.join(bin_dir, "lwm"), "run", "--task", task, "--pipeline", pipeline, "--seed", str(seed),
               "--episodes", str(episodes), "--out", str(out), "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        return lwm.load_result(out)
    over = {s.split("=", 1)[0]: s.split("=", 1)[1] for s in sets}
    return lwm.run(task, pipeline=pipeline, seed=seed, episodes=episodes, out=out, overrides=over)
