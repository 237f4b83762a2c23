-- Reference program for metaworld/plate-slide-side (plays the LLM's part offline).
-- Close the claws, come down beside the plate's +x face low over the table and push it along -x
-- towards the goal, no further than x = -0.25 (the wrist stays clear of the net's crossbar) and
-- no lower in y than 0.6 (the plate's joint stops there).
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ox, oy, oz = init_obj[1], init_obj[2], init_obj[3]
  local z = 0.025                     -- the claws' bottom 1 cm above the table
  local side = 0.065                  -- plate half size 0.05, claws' half width 0.01, 5 mm
  local tx, ty = math.max(goal[1], -0.25), math.max(goal[2], 0.6)
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, zz, obj) w[#w + 1] = { { x, y, zz }, obj, g, 1.0 } end
  local plate = { ox, oy, oz }
  add(init_ee[1], init_ee[2], init_ee[3], plate)
  add(ox + side, oy, 0.1, plate)
  add(ox + side, oy, z, plate)
  add(tx + side - 0.005, ty, z, { tx, ty, oz })
  return w
end
