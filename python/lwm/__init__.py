"""lwm for Python: every task as a Gymnasium-style environment, the planner as an oracle,
vectorised stepping in C++ threads, units run as the CLI runs them, and the learner's exported
policy. README.md, "Python", shows the use; python/src/ holds the C++ side."""
from . import _paths
from . import _lwm

_lwm.configure([_paths.PLUGIN_DIR], _paths.ASSET_DIR, _paths.CONFIG_DIR)

from ._lwm import PlannerError, cameras, episode_seed  # noqa: E402
from ._gym import gym_id, register_all as _register_all  # noqa: E402
from .env import Env, VectorEnv, make  # noqa: E402
from .policy import Policy, load_policy  # noqa: E402
from .results import load_result, run  # noqa: E402
from .spaces import Box  # noqa: E402

_tasks = None


def tasks():
    """Every task of every family, "family/task" (dynamic variants included)."""
    global _tasks
    if _tasks is None:
        _tasks = list(_lwm.tasks())
    return list(_tasks)


try:
    _register_all(tasks)
except Exception as _e:  # registration is a convenience; never break the import
    import warnings

    warnings.warn(f"lwm: gymnasium registration failed: {_e}")

__all__ = ["Box", "Env", "PlannerError", "Policy", "VectorEnv", "episode_seed", "gym_id", "load_policy",
           "load_result", "make", "run", "tasks"]
