#!/usr/bin/env python3
"""Writes the seed corpora of tools/fuzz (docs/fuzzing.md) from the repository's own configs,
assets and test cases. Run it after a format changes; the corpora are committed."""
import json
import pathlib
import shutil
import struct

here = pathlib.Path(__file__).resolve().parent
root = here.parent.parent
corpus = here / "corpus"


def put(target, name, data):
    d = corpus / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def copy(target, src):
    put(target, src.name, src.read_bytes())


shutil.rmtree(corpus, ignore_errors=True)

# --- config_xml: pipelines and experiments ------------------------------------------------------
for name in ["lwm", "lwm-feedback", "lwm-dpo-plus", "lwm-llm-direct", "sac"]:
    copy("config_xml", root / "config/pipelines" / f"{name}.xml")
for name in ["quick", "paper-fig3", "learning-reach"]:
    copy("config_xml", root / "config/experiments" / f"{name}.xml")
put("config_xml", "run-all.xml", """<pipeline name="all">
  <task name="metaworld/reach" variant="dynamic"/>
  <run episodes="3" seed="18446744073709551615" budget="0" terminate_on_success="false"
       advance_tolerance="1e-3" substate_steps="1" gripper_steps="1" gripper_still="0.01" max_replans="0"/>
  <world_model plugin="reference"/><codespace plugin="lua"/><upsample plugin="linear"/><action plugin="newton"/>
</pipeline>
""")
put("config_xml", "sets.xml", """<experiment name="sets">
  <task name="*/*"/><task name="metaworld/push"/>
  <pipeline name="lwm"/><pipeline name="sac"/>
  <seeds list="0 4 7"/>
  <set key="learner.utd" value="2" pipeline="sac" task="metaworld/push"/>
  <limits unit_timeout_s="3600"/>
  <doc>scoped overrides</doc>
</experiment>
""")
put("config_xml", "seeds-range.xml", """<experiment><task name="maze/u"/><pipeline name="lwm"/>
<seeds first="5" count="3"/></experiment>
""")

# --- scene_urdf: scenes (the shipped includes and robots are reachable) and URDFs ---------------
for rel in ["metaworld/reach.xml", "metaworld/sawyer_table.xml", "robosuite/door.xml",
            "kitchen/kitchen.xml"]:
    copy("scene_urdf", root / "assets/scenes" / rel)
put("scene_urdf", "bodies.xml", """<scene name="bodies" gravity="0 0 -9.81">
  <body name="base" pos="0 0 0.1" euler="0 0 1.57">
    <geom type="box" size="0.1 0.1 0.1" collide="false"/>
    <site name="tip" pos="0 0 0.2"/>
    <body name="lid" pos="0 0 0.1" mass="0.2" inertia="0.01 0.01 0.01" com="0 0 0.01">
      <joint type="hinge" axis="1 0 0" range="-1 1" damping="0.1" stiffness="2" springref="0.5"
             friction="0.01" maxvel="3" effort="5"/>
      <geom type="capsule" size="0.01 0.05" quat="0.7071 0.7071 0 0" friction="0.5"/>
    </body>
  </body>
  <body name="puck" pos="0 0.6 0.02" mass="0.75"><joint type="free"/>
    <geom type="cylinder" size="0.02 0.02"/></body>
  <body name="slider" parent="base" mass="1"><joint name="s" type="slide" axis="0 1 0"/>
    <geom type="sphere" size="0.03"/></body>
  <robot name="panda" urdf="robots/panda.urdf" pos="0 -0.3 0" quat="1 0 0 0"/>
</scene>
""")
put("scene_urdf", "two-links.urdf", """<?xml version="1.0"?>
<robot name="two">
  <link name="base"><collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="arm">
    <inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
    <collision name="capsule_arm"><origin xyz="0 0 0.1" rpy="0 1.57 0"/>
      <geometry><cylinder radius="0.02" length="0.2"/></geometry></collision>
    <contact><lateral_friction value="1.5"/></contact>
  </link>
  <link name="finger">
    <inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <collision><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="2"/>
    <dynamics damping="0.1" friction="0.01"/></joint>
  <joint name="slide" type="prismatic"><parent link="arm"/><child link="finger"/>
    <axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="10" velocity="0.2"/>
    <mimic joint="shoulder" multiplier="0.5" offset="0"/></joint>
</robot>
""")

# --- reply: one finish-reason byte (0 stop, 1 length), then the reply text ----------------------
program = (root / "assets/programs/metaworld/reach.lua").read_text()
replies = {
    "fenced": "Here is the program:\n```lua\n" + program + "```\n",
    "bare": program,
    "two-blocks": "Sure! First the idea:\n```\nsteps = 2\n```\nHere is the program:\n~~~lua {title=x}\n"
                  "generate_trajectory = function(init_obj, goal, init_ee, init_gripper)\n"
                  "  return {}\nend\n~~~\n",
    "python": "```python\ndef generate_trajectory(init_obj, goal, init_ee, init_gripper):\n    return []\n```\n",
    "no-program": "```lua\nlocal x = 1\n```\n",
    "json-list": "Here you go:\n```json\n[[[0.0, 0.6, 0.2], [0.1, 0.7, 0.06], [-0.1, 0.8, 0.2], 0],\n"
                 " [[-0.1, 0.8, 0.2], [0.1, 0.7, 0.06], [-0.1, 0.8, 0.2], 0.5]]\n```",
    "json-object": '{"waypoints": [[[0, 0.6, 0.2], [0.1, 0.7, 0.06], [-0.1, 0.8, 0.2], true, "x\\n"]]}',
    "lua-list": "```lua\n{ {{0.0, 0.6, 0.2}, {0.1, 0.7, 0.06}, {-0.1, 0.8, 0.2}, 0}, -- one\n"
                "  {{-0.1, 0.8, 0.2}, {0.1, 0.7, 0.06}, {-0.1, 0.8, 0.2}, 1} } -- '{'\n```",
}
for name, text in replies.items():
    put("reply", name, b"\0" + text.encode())
put("reply", "cut", b"\1```lua\r\nfunction generate_trajectory(a, b")

# --- trajectory: a Lua value built by trajectory_fuzz.cpp's ops, or a wire message ---------------
NUM, INT, VAL, BOOL, STR, NIL, TABLE, APPEND, KEY, NAME, META, SELF = 0, 1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13


def number(v):
    return bytes([NUM]) + struct.pack("<d", v)


def vec(x, y, z):
    return bytes([TABLE]) + b"".join(number(v) + bytes([APPEND]) for v in (x, y, z)) + bytes([APPEND])


def waypoint(ee, grip):
    return (bytes([TABLE]) + vec(*ee) + vec(0.0, 0.6, 0.02) + vec(0.1, 0.8, 0.2) + grip +
            bytes([APPEND]) + bytes([APPEND]))


rules = bytes([0xC0])  # 1000 waypoints, workspace checked
good = rules + bytes([TABLE]) + waypoint((0, 0.6, 0.2), number(0.0)) + waypoint((0.1, 0.7, 0.1), bytes([BOOL, 1]))
put("trajectory", "two-waypoints", good)
put("trajectory", "outside", rules + bytes([TABLE]) + waypoint((2, 0.6, 0.2), number(1.5)))
put("trajectory", "named", bytes([0x18, TABLE, TABLE, INT, 129, NAME, 4, STR, 3]) + b"abc" + bytes([APPEND]))
put("trajectory", "holes", bytes([0x01, TABLE, TABLE, KEY, 20, VAL, 10, APPEND, SELF, TABLE, META]))


def wire(ok, feedback, waypoints):
    out = bytes([1 if ok else 0]) + struct.pack("<I", len(feedback)) + feedback
    out += struct.pack("<I", len(waypoints))
    for w in waypoints:
        out += b"".join(struct.pack("<d", v) for v in w)
    return out


put("trajectory", "wire-ok", wire(True, b"", [[0, 0.6, 0.2, 0, 0.6, 0.02, 0.1, 0.8, 0.2, 0]] * 2))
put("trajectory", "wire-error", wire(False, b"generate_trajectory returned nothing (nil)", []))

# --- llm_cache: entries for the request of llm_cache_fuzz.cpp -----------------------------------
request = {"endpoint": "http://127.0.0.1:1/v1/chat/completions",
           "messages": [{"content": "Write generate_trajectory.", "role": "user"}],
           "model": "m", "temperature": 0}


def entry(response, req=request):
    return json.dumps({"key": "k", "request": req, "response": response}, indent=1, sort_keys=True) + "\n"


def chat(content, finish="stop"):
    return {"id": "x", "object": "chat.completion",
            "choices": [{"index": 0, "finish_reason": finish, "message": {"role": "assistant", "content": content}}]}


put("llm_cache", "hit", entry(chat(replies["fenced"])))
put("llm_cache", "parts", entry({"choices": [{"finish_reason": "length", "message": {
    "content": [{"type": "text", "text": "```lua\nfunction generate_trajectory("}, {"text": "a)\nend\n```"}]}}]}))
put("llm_cache", "error-body", entry({"error": {"message": "model overloaded", "type": "server_error", "code": None}}))
put("llm_cache", "no-choices", entry({"choices": []}))
put("llm_cache", "other-request", entry(chat("x"), dict(request, model="other")))
put("llm_cache", "not-an-entry", '{"key": "k", "response": 1}')
put("llm_cache", "truncated", entry(chat(replies["bare"]))[:150])
