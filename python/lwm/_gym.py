"""Registers every task with gymnasium when it is importable: lwm/<family>-<task>-v0."""
from .spaces import _gymnasium


def gym_id(task):
    """The gymnasium id of a task: "metaworld/reach" -> "lwm/metaworld-reach-v0"."""
    return "lwm/" + task.replace("/", "-") + "-v0"


def register_all(tasks):
    """Registers every task of `tasks()` once; False when gymnasium is not importable (then the
    family plugins are not even loaded)."""
    if _gymnasium is None:
        return False
    registry = _gymnasium.envs.registration.registry
    for t in tasks():
        if gym_id(t) not in registry:
            _gymnasium.register(id=gym_id(t), entry_point="lwm.env:Env", kwargs={"name": t})
    return True
