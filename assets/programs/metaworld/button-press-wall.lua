-- Reference program for metaworld/button-press-wall (plays the LLM's part offline).
-- Close the claws, rise over the wall (top z = 0.15 at y [0.59, 0.61]), lower the claws into the
-- gap between the wall and the button's cap with ee 0.015 m above the cap's centre (the palm then
-- clears both), and push along +y by 0.05 m of the 0.06 m travel.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local fx, fy, fz = init_obj[1], init_obj[2], init_obj[3]
  local wall_y_max, over_z = 0.61, 0.25
  local front = 0.015                 -- the closed claws span y +-0.015 m around ee
  local gap_y = 0.5 * (wall_y_max + fy)   -- midway between the wall and the cap face
  local z = fz + 0.015
  local press = 0.05
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, zz, obj) w[#w + 1] = { { x, y, zz }, obj, g, 1.0 } end
  local face = { fx, fy, fz }
  add(init_ee[1], init_ee[2], init_ee[3], face)
  add(init_ee[1], init_ee[2], over_z, face)
  add(fx, gap_y, over_z, face)
  add(fx, gap_y, z, face)
  for _ = 1, 3 do add(fx, fy - front + press, z, { fx, fy + press, fz }) end
  return w
end
