-- Reference program for metaworld/peg-unplug-side (plays the LLM's part offline).
-- Come down over the plug's box with the gripper open, ee 0.01 m behind obj and 0.008 m above it
-- (the palm clears the box's top and the knob), close the pads across the box's 0.076 m and let
-- the grip settle, then pull the plug out along +x at 5 mm per step and hold it at the goal.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ox, oy, oz = init_obj[1], init_obj[2], init_obj[3]
  local gx = ox - 0.01
  local gz = oz + 0.008
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj) w[#w + 1] = { { x, y, z }, obj, g, grip } end
  local o0 = { ox, oy, oz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, o0)
  add(gx, oy, gz + 0.08, 0.0, o0)
  add(gx, oy, gz, 0.0, o0)
  for _ = 1, 3 do add(gx, oy, gz, 1.0, o0) end    -- close, let the grip settle
  local pull = goal[1] - ox                        -- obj brought onto the goal
  local n = math.ceil(pull / 0.005)
  for i = 1, n do
    local d = pull * i / n
    add(gx + d, oy, gz, 1.0, { ox + d, oy, oz })
  end
  for _ = 1, 3 do add(gx + pull, oy, gz, 1.0, { goal[1], oy, oz }) end
  return w
end
