-- Reference program for metaworld/window-open (plays the LLM's part offline).
-- Close the claws, come in from the front to the -x side of the handle bar, 1 cm below its middle
-- and 1 cm in front of it, and push along +x through the pane's whole 0.2 m travel.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ox, oy, oz = init_obj[1], init_obj[2], init_obj[3]
  local x = ox - 0.01                 -- obj is 0.026 m on the bar's -x side: claws 0.008 m clear
  local y, z = oy - 0.01, oz - 0.01
  local push = goal[1] - ox + 0.015   -- the pane's full travel, into its stop
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(xx, yy, zz, obj) w[#w + 1] = { { xx, yy, zz }, obj, g, 1.0 } end
  local obj0 = { ox, oy, oz }
  add(init_ee[1], init_ee[2], init_ee[3], obj0)
  add(x, y - 0.1, z, obj0)
  add(x, y, z, obj0)
  for _ = 1, 3 do add(x + push, y, z, { ox + push - 0.015, oy, oz }) end
  return w
end
