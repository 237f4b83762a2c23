-- Reference program for metaworld/button-press-topdown (plays the LLM's part offline).
-- Close the claws into a compact block, go above the button's cap, lower onto it and press down
-- by 0.05 m of the 0.06 m travel.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local fx, fy, fz = init_obj[1], init_obj[2], init_obj[3]
  local below = 0.015                 -- the closed claws reach 0.015 m below ee
  local press = 0.05
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, obj) w[#w + 1] = { { x, y, z }, obj, g, 1.0 } end
  local face = { fx, fy, fz }
  add(init_ee[1], init_ee[2], init_ee[3], face)
  add(fx, fy, fz + below + 0.06, face)
  add(fx, fy, fz + below + 0.003, face)
  for _ = 1, 3 do add(fx, fy, fz + below - press, { fx, fy, fz - press }) end
  return w
end
