-- Reference program for metaworld/handle-press (plays the LLM's part offline).
-- Close the claws into a compact block, come down onto the grip's top, facing the robot,
-- and press the handle down at 5 mm per step until obj is 5 mm below the goal's height (the
-- handle then rests at the bottom of its travel).
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ox, oy, oz = init_obj[1], init_obj[2], init_obj[3]
  local below = 0.015                 -- the closed claws reach 0.015 m below ee
  local bottom = goal[3] - 0.005
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(z, obj) w[#w + 1] = { { ox, oy, z + below }, obj, g, 1.0 } end
  w[1] = { { init_ee[1], init_ee[2], init_ee[3] }, { ox, oy, oz }, g, 1.0 }
  add(oz + 0.05, { ox, oy, oz })
  add(oz + 0.003, { ox, oy, oz })
  local z = oz
  while z > bottom do
    z = math.max(z - 0.005, bottom)
    add(z, { ox, oy, z })
  end
  return w
end
