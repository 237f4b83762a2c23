-- Reference program for metaworld/door-close (plays the LLM's part offline).
-- The hinge is at goal + (-0.36, 0.118, 0). Close the claws, come in from the -x side above the
-- handle's height, put them against the open panel's front near its top, 0.33 m from the hinge,
-- and carry them along the circle about the hinge back to the shut position: the claws push the
-- panel round. Their distance from the panel is the closed claws' half extent along the panel's
-- normal (0.01 m across x, 0.015 m across y), less 3 mm so that they press on it.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local hx, hy = goal[1] - 0.36, goal[2] + 0.118   -- hinge
  local z = goal[3] + 0.095
  local r = 0.33
  local open, steps = -1.5708, 24
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function rotate(x, y, a)
    local c, s = math.cos(a), math.sin(a)
    return x * c - y * s, x * s + y * c
  end
  local function at(a, out)           -- ee against the panel's front at angle a, `out` further off
    local n = 0.01 * math.abs(math.sin(a)) + 0.015 * math.abs(math.cos(a))
    local x, y = rotate(r, -(0.01 + n - 0.003 + out), a)
    return hx + x, hy + y
  end
  local function handle(a)
    local x, y = rotate(0.3, -0.08, a)
    return { hx + x, hy + y, goal[3] }
  end
  local function add(x, y, zz, obj) w[#w + 1] = { { x, y, zz }, obj, g, 1.0 } end
  local h0 = { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], h0)
  local x, y = at(open, 0.06)
  add(x, y, z, h0)
  x, y = at(open, 0)
  add(x, y, z, h0)
  for i = 1, steps do
    local a = open * (1 - i / steps)
    x, y = at(a, 0)
    add(x, y, z, handle(a))
  end
  return w
end
