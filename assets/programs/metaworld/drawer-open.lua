-- Reference program for metaworld/drawer-open (plays the LLM's part offline).
-- Close the claws, go above the gap between the handle bar and the drawer front, lower the claws
-- into it (the palm passes over the bar), and pull along -y by 0.158 m of the 0.16 m travel.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local hx, hy, hz = init_obj[1], init_obj[2], init_obj[3]
  local y = hy + 0.033                -- bar radius 0.01 + claws' half depth 0.015 + 8 mm
  local z = hz - 0.005
  local pull = 0.158
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, yy, zz, obj) w[#w + 1] = { { x, yy, zz }, obj, g, 1.0 } end
  local handle0 = { hx, hy, hz }
  add(init_ee[1], init_ee[2], init_ee[3], handle0)
  add(hx, y, z + 0.12, handle0)
  add(hx, y, z, handle0)
  for _ = 1, 3 do add(hx, y - pull, z, { hx, hy - pull, hz }) end
  return w
end
