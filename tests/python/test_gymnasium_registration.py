"""With gymnasium importable, lwm uses its Box spaces and registers every task. Debian 12 does not
package gymnasium, so a stand-in with the API lwm uses (spaces.Box, Env, register,
envs.registration.registry) is put first on the path of a fresh interpreter."""
import os
import subprocess
import sys
import textwrap

STAND_IN = '''
import types
registry = {}
class Env:
    pass
class Box:
    def __init__(self, low, high, dtype=None):
        self.low, self.high, self.dtype, self.shape = low, high, dtype, low.shape
    def seed(self, seed=None):
        self.seeded = seed
def register(id, entry_point, kwargs):
    registry[id] = (entry_point, kwargs)
spaces = types.SimpleNamespace(Box=Box)
envs = types.SimpleNamespace(registration=types.SimpleNamespace(registry=registry))
'''

CHECK = '''
import gymnasium, lwm
assert len(gymnasium.registry) == len(lwm.tasks()), (len(gymnasium.registry), len(lwm.tasks()))
entry, kwargs = gymnasium.registry["lwm/metaworld-reach-v0"]
assert entry == "lwm.env:Env" and kwargs == {"name": "metaworld/reach"}
assert "lwm/maze-paper-dynamic-v0" in gymnasium.registry
module, cls = entry.split(":")
env = getattr(__import__(module, fromlist=[cls]), cls)(**kwargs)
assert isinstance(env, gymnasium.Env)
assert isinstance(env.action_space, gymnasium.spaces.Box) and isinstance(env.observation_space, gymnasium.spaces.Box)
obs, info = env.reset(seed=0)
assert obs.shape == env.observation_space.shape
print("ok")
'''


def test_gymnasium_spaces_and_registration(tmp_path):
    (tmp_path / "gymnasium.py").write_text(textwrap.dedent(STAND_IN))
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path)] + [p for p in [env.get("PYTHONPATH")] if p])
    out = subprocess.run([sys.executable, "-c", CHECK], env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"
