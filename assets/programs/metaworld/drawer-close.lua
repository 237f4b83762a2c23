-- Reference program for metaworld/drawer-close (plays the LLM's part offline).
-- Close the claws, go to the front of the handle bar (the side facing the robot), lower them
-- there, and push along +y by the drawer's 0.15 m of opening and 5 mm more, into its stop.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ox, oy, oz = init_obj[1], init_obj[2], init_obj[3]
  local y = oy - 0.085                -- bar 0.05 in front, its radius 0.01, claws' half depth 0.015, 1 cm
  local push = goal[2] - oy + 0.005
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, yy, zz, obj) w[#w + 1] = { { x, yy, zz }, obj, g, 1.0 } end
  local front0 = { ox, oy, oz }
  add(init_ee[1], init_ee[2], init_ee[3], front0)
  add(ox, y, math.max(init_ee[3], oz + 0.1), front0)
  add(ox, y, oz, front0)
  for _ = 1, 3 do add(ox, y + push, oz, { ox, oy + push - 0.005, oz }) end
  return w
end
