-- Reference program for metaworld/door-unlock (plays the LLM's part offline).
-- The lever's pin is at obj + (0.01, 0.015, 0.09) while the lever hangs down. The claws cannot
-- push up (the palm above them is wider), so the lever is turned with the palm's upper +x edge,
-- E = ee + (0.025, 0, 0.105), ee 0.052 m in front of the pin in y: the back of the palm's top is
-- then under the lever, the wrist in front of it and the palm clear of the door. Close the claws,
-- come down beside the hanging lever, away from it in x, until E is 0.08 m below the pin, and carry
-- E round the circle about the pin, 3 mm into the lever's face, from hanging down to nearly +x.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local px, py, pz = init_obj[1] + 0.01, init_obj[2] + 0.015, init_obj[3] + 0.09   -- pin
  local ex, ez = 0.025, 0.105          -- the palm's edge from ee
  local r, face = 0.08, 0.01 - 0.003   -- along the lever; its half thickness, less the press
  local y = py - 0.052
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, yy, z, obj) w[#w + 1] = { { x, yy, z }, obj, g, 1.0 } end
  local function edge(q)               -- ee with E on the lever's pushed face at joint q
    local dx, dz = math.cos(q), -math.sin(q)     -- along the lever
    local mx, mz = math.sin(q), math.cos(q)      -- the way the face moves as q falls
    return px + r * dx - face * mx - ex, pz + r * dz - face * mz - ez
  end
  local function obj(q)
    return { px + 0.09 * math.cos(q) - 0.01 * math.sin(q), init_obj[2], pz - 0.09 * math.sin(q) - 0.01 * math.cos(q) }
  end
  local o0 = { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], o0)
  local x0, z0 = edge(1.5708)
  add(x0 - 0.04, y, init_ee[3], o0)     -- beside the lever, 4 cm off in x
  add(x0 - 0.04, y, z0, o0)
  local steps = 20
  for i = 0, steps do
    local q = 1.5708 - (1.5708 - 0.1) * i / steps
    local x, z = edge(q)
    add(x, y, z, obj(q))
  end
  return w
end
