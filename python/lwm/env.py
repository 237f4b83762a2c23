"""Gymnasium-style environments over lwm's tasks (the C++ side: python/src/env_core.hpp)."""
import numpy as np

from . import _lwm
from .spaces import _gymnasium, box

# Stage slots of a pipeline file (engine/include/lwm/kinds.hpp), plus run and task settings.
SLOTS = tuple(_lwm.stage_slots())
SETTINGS = SLOTS + ("run", "task")

_Base = _gymnasium.Env if _gymnasium is not None else object


def overrides(values):
    """{key: value} -> (stage overrides "SLOT=PLUGIN", set overrides "SLOT.KEY=VALUE").

    Keys: "SLOT.KEY" (a parameter), "SLOT" with a plugin name, or "SLOT" with a dict of its
    parameters (a "plugin" entry in it puts that plugin in the slot)."""
    stages, sets = [], []
    for key, value in (values or {}).items():
        slot, dot, param = str(key).partition(".")
        if slot not in SETTINGS:
            raise ValueError(f"unknown setting {key!r}: use SLOT, SLOT.KEY or SLOT={{KEY: VALUE}}, "
                             f"SLOT one of {', '.join(SETTINGS)}")
        if dot:
            sets.append(f"{slot}.{param}={_text(value)}")
        elif isinstance(value, dict):
            for k, v in value.items():
                if k == "plugin" and slot in SLOTS:
                    stages.append(f"{slot}={v}")
                else:
                    sets.append(f"{slot}.{k}={_text(v)}")
        elif slot in SLOTS and isinstance(value, str):
            stages.append(f"{slot}={value}")
        else:
            raise ValueError(f"{key!r}: give a plugin name or a dict of parameters, not {value!r}")
    return stages, sets


def _text(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    return str(v)


class Env(_Base):
    """One task as a Gymnasium environment.

    reset(seed=None, options=None) -> (obs, info); step(action) -> (obs, reward, terminated,
    truncated, info). Episode k after reset(seed=s) (or make(name, seed=s)) starts from
    lwm.episode_seed(s, k): the CLI's k-th planner episode with --seed s.
    options={"task_seed": t} resets the task with exactly t (the seeds result files record).
    terminated: the task ended (a physics fault; a success with terminate_on_success);
    truncated: the task's horizon was reached.

    render_mode="rgb_array": render() returns the scene as an (height, width, 3) uint8 array,
    drawn offscreen from `camera`, one of lwm.cameras(family) (Meta-World: corner, corner2,
    corner3, topview, front; the first is the default)."""

    metadata = {"render_modes": ["rgb_array"]}
    render_mode = None

    def __init__(self, name, seed=None, terminate_on_success=False, render_mode=None, camera=None,
                 width=480, height=480, **family_options):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: lwm renders only 'rgb_array' (or None)")
        for what, v in (("width", width), ("height", height)):
            if isinstance(v, bool) or not isinstance(v, int) or not 16 <= v <= 4096:
                raise ValueError(f"{what} {v!r}: give a whole number of pixels from 16 to 4096")
        self._core = _lwm.EnvCore(str(name), seed, bool(terminate_on_success), family_options)
        s = self._core.spec
        family = str(name).split("/", 1)[0]
        known = _lwm.cameras(family)
        if camera is not None and camera not in known:
            raise ValueError(f"no camera {camera!r} for task family {family} (known: {', '.join(known)})")
        self.render_mode = render_mode
        self.camera = camera if camera is not None else known[0]
        self.render_size = (int(height), int(width))
        self.name = self._core.name
        self.task_spec = s
        self.horizon = s["horizon"]
        self.observation_space = box(s["obs_low"], s["obs_high"])
        self.action_space = box(s["action_low"], s["action_high"], seed=seed)

    def reset(self, *, seed=None, options=None):
        task_seed = None
        if options:
            unknown = set(options) - {"task_seed"}
            if unknown:
                raise ValueError(f"unknown reset options {sorted(unknown)}; known: task_seed")
            task_seed = options.get("task_seed")
        return self._core.reset(seed, task_seed)

    def step(self, action):
        return self._core.step(action)

    def state(self):
        """The program-level state: ee (tool centre point), obj, goal, gripper closure."""
        return self._core.state()

    @property
    def elapsed(self):
        """Steps taken in this episode."""
        return self._core.elapsed

    @property
    def episode_seed(self):
        """The task seed this episode was reset with."""
        return self._core.episode_seed

    # --- the planner as an oracle -------------------------------------------------------------
    def set_planner(self, pipeline="lwm", **stage_overrides):
        """The planner that planner_action() and run_planner() use: a pipeline with overrides
        (overrides() explains their keys), e.g. upsample={"max_step": 0.005}."""
        stages, sets = overrides(stage_overrides)
        self._core.set_planner(pipeline, stages, sets)

    def plan(self, world_model="reference", pipeline="lwm", **stage_overrides):
        """Runs the world model, code space and upsampler for this episode's initial state.

        Returns {"waypoints", "substates"}: arrays with rows [ee xyz, obj xyz, goal xyz,
        gripper], plus the program's "source" and "origin" and the world model's label."""
        if isinstance(world_model, dict):
            stage_overrides = dict(stage_overrides, world_model=world_model)
        else:
            stage_overrides = dict(stage_overrides, world_model=str(world_model))
        stages, sets = overrides(stage_overrides)
        return self._core.plan(pipeline, stages, sets)

    def planner_action(self):
        """The action planner's action in the current state (lwm.PlannerError without a plan).
        The planner follows the episode whoever acts, so it serves as a DAgger oracle."""
        return self._core.planner_action()

    def run_planner(self, seed=None):
        """Resets (as reset(seed=seed)) and rolls out one planner episode. Returns its transitions
        as arrays: obs, actions, rewards, next_obs, terminated, truncated, success, and
        episode_seed, planned (the sub-states' end-effector path), episode_success."""
        return self._core.run_planner(seed)

    def render(self):
        """With render_mode="rgb_array", the current scene as an (height, width, 3) uint8 array
        from self.camera; None otherwise (Gymnasium's rule)."""
        if self.render_mode != "rgb_array":
            return None
        h, w = self.render_size
        return _lwm.render(self._core, self.camera, w, h)

    def close(self):
        pass


def make(name, seed=None, terminate_on_success=False, **family_options):
    """An Env for task `name` ("family/task"; lwm.tasks() lists them)."""
    return Env(name, seed=seed, terminate_on_success=terminate_on_success, **family_options)


class VectorEnv:
    """n copies of one task stepped in C++ threads, the GIL released.

    Copy i is make(name, seed + i). Batched arrays in and out; autoreset in the same step: a copy
    whose episode ended returns its reset observation, and info["final_observation"][i] holds
    its last one (info["_final_observation"] marks which). info holds the step's own values
    (success, the task's keys) as arrays, and each copy's episode_seed after the step.

    threads: 0 for min(n, cores); copy i always runs on thread i % threads. spin_us: how long an
    idle thread spins for the next step before it sleeps (0: at once); spinning saves the
    wake-up, tens of microseconds per step on a virtual machine."""

    metadata = {"autoreset_mode": "same-step"}

    def __init__(self, name, n, seed=None, terminate_on_success=False, threads=0, spin_us=500,
                 **family_options):
        self._core = _lwm.VectorEnvCore(str(name), int(n), seed, bool(terminate_on_success), family_options,
                                        int(threads), int(spin_us))
        one = Env(name, seed=seed, terminate_on_success=terminate_on_success, **family_options)
        self.name = one.name
        self.num_envs = self._core.num_envs
        self.threads = self._core.threads
        self.single_observation_space = one.observation_space
        self.single_action_space = one.action_space
        self.horizon = one.horizon
        s = one.task_spec
        self.observation_space = box(np.tile(s["obs_low"], (self.num_envs, 1)), np.tile(s["obs_high"], (self.num_envs, 1)))
        self.action_space = box(np.tile(s["action_low"], (self.num_envs, 1)),
                                np.tile(s["action_high"], (self.num_envs, 1)), seed=seed)

    def reset(self, *, seed=None, options=None):
        if options:
            raise ValueError("VectorEnv.reset takes no options")
        return self._core.reset(seed)

    def step(self, actions):
        return self._core.step(actions)

    def close(self):
        pass
