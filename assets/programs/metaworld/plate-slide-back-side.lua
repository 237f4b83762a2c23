-- Reference program for metaworld/plate-slide-back-side (plays the LLM's part offline).
-- Close the claws, come down onto the plate's top 2 cm along +x from its centre, pressing 3 mm into
-- it, and drag it by friction along +x to the goal.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ox, oy, oz = init_obj[1], init_obj[2], init_obj[3]
  local dx = 0.02                     -- where the claws press, from the plate's centre
  local z = oz + 0.015 + 0.015 - 0.003  -- the plate's top, the claws' reach below ee, 3 mm in
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, zz, obj) w[#w + 1] = { { x + dx, y, zz }, obj, g, 1.0 } end
  local plate = { ox, oy, oz }
  add(init_ee[1], init_ee[2], init_ee[3], plate)
  add(ox, oy, z + 0.07, plate)
  add(ox, oy, z, plate)
  add(goal[1], goal[2], z, { goal[1], goal[2], oz })
  return w
end
