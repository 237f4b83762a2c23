-- Reference program for metaworld/dial-turn (plays the LLM's part offline).
-- The dial's axis is at goal - (0, 0.03, 0.03). Close the claws, come down beside the grip bar's
-- -y end on its -x side, 0.032 m from the axis, ee 0.055 m above the table, and carry the claws
-- round the circle about the axis, turning the knob towards +x by 1.65 rad (the rule needs
-- about 1.37). Their distance from the bar's side is the closed claws' half extent along the
-- push (0.01 m across x, 0.015 m across y) plus the bar's half width, less 3 mm so that they
-- press on it.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ax, ay = goal[1], goal[2] - 0.03
  local z = 0.055
  local r, turn, steps = 0.032, 1.65, 16
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function rotate(x, y, a)
    local c, s = math.cos(a), math.sin(a)
    return x * c - y * s, x * s + y * c
  end
  local function at(a, out)           -- ee beside the bar at angle a, `out` further off
    local n = 0.01 * math.abs(math.cos(a)) + 0.015 * math.abs(math.sin(a))
    local x, y = rotate(-(0.015 + n - 0.003 + out), -r, a)
    return ax + x, ay + y
  end
  local function obj(a)
    local x, y = rotate(0, -0.05, a)
    return { ax + x, ay + y, init_obj[3] }
  end
  local function add(x, y, zz, o) w[#w + 1] = { { x, y, zz }, o, g, 1.0 } end
  local o0 = { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], o0)
  local x, y = at(0, 0.03)
  add(x, y, z + 0.06, o0)
  add(x, y, z, o0)
  for i = 0, steps do
    local a = turn * i / steps
    x, y = at(a, 0)
    add(x, y, z, obj(a))
  end
  return w
end
