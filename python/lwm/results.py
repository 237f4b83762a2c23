"""Units and their result files: lwm.run runs one (task, pipeline, seed) as `lwm run` does and
returns its result.json as a dict; lwm.load_result reads one (format "lwm-result-1",
engine/src/run_report.cpp)."""
import json
import os

from . import _lwm
from .env import overrides as _overrides

RESULT_FORMAT = "lwm-result-1"


def run(task, pipeline="lwm", seed=0, overrides=None, episodes=None, out=None, quiet=True, resume=False):
    """Runs one unit: `task` ("family/task") with `pipeline` (a file or a name in
    config/pipelines/) and `seed`. `overrides` maps "SLOT.KEY" to a value, "SLOT" to a plugin
    name or a dict of parameters, as `lwm run --set/--stage` do (e.g. {"run.budget": 2000,
    "learner": {"utd": 2}}). Writes pipeline.xml, result.json (and a learner's checkpoints/,
    policy.pt among them) into `out` (default results/<family>-<task>/<pipeline>-s<seed>) and
    returns the result as a dict, with "result_file" added. A learner that failed is in
    result["learning"]["error"], as the CLI records it."""
    stages, sets = _overrides(overrides)
    sets = [f"task.name={task}"] + sets
    if seed is not None:
        sets.append(f"run.seed={_whole(seed, 'seed')}")
    if episodes is not None:
        sets.append(f"run.episodes={_whole(episodes, 'episodes')}")
    path = _lwm.run_unit(str(pipeline), stages, sets, "" if out is None else os.fspath(out), bool(quiet), bool(resume))
    result = load_result(path)
    result["result_file"] = path
    return result


def _whole(v, what):
    if isinstance(v, bool) or not isinstance(v, int) or v < 0:
        raise ValueError(f"{what} must be a whole number >= 0, not {v!r}")
    return v


def load_result(path):
    """Reads a unit's result.json (or the folder holding one) into a dict."""
    path = os.fspath(path)
    if os.path.isdir(path):
        path = os.path.join(path, "result.json")
    with open(path, encoding="utf-8") as f:
        try:
            result = json.load(f)
        except json.JSONDecodeError as e:
            raise ValueError(f"{path}: not JSON ({e})") from e
    if not isinstance(result, dict) or result.get("format") != RESULT_FORMAT:
        raise ValueError(f"{path}: not an lwm result file (format {RESULT_FORMAT})")
    return result
