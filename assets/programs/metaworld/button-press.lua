-- Reference program for metaworld/button-press (plays the LLM's part offline).
-- Close the claws into a compact block, line it up in front of the button's cap (ee 0.015 m above
-- the cap's centre, so the palm clears the cap), then push along +y by 0.055 m of the 0.06 m travel.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local fx, fy, fz = init_obj[1], init_obj[2], init_obj[3]
  local z = fz + 0.015
  local front = 0.015                 -- the closed claws reach 0.015 m ahead of ee in y
  local press = 0.055
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, zz, obj) w[#w + 1] = { { x, y, zz }, obj, g, 1.0 } end
  local face = { fx, fy, fz }
  add(init_ee[1], init_ee[2], init_ee[3], face)
  add(fx, fy - 0.08, z, face)
  add(fx, fy - front - 0.005, z, face)
  for _ = 1, 3 do add(fx, fy - front + press, z, { fx, fy + press, fz }) end
  return w
end
