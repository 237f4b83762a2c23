-- Reference program for metaworld/coffee-button (plays the LLM's part offline).
-- Close the claws into a compact block, move forward at the start's height to 6 cm in front of the
-- button, rise there to ee z 0.337 (rising close to the robot first sends the arm's IK into a
-- folded branch; at that height the palm, ahead of the claws, passes over the machine's head) and
-- press the upper part of the button's face along +y by 0.025 m of its 0.03 m travel.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local fx, fy, fz = init_obj[1], init_obj[2], init_obj[3]
  local ahead = 0.015                 -- the closed claws reach 0.015 m ahead of ee
  local z = 0.337
  local press = 0.025
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(y, obj) w[#w + 1] = { { fx, y, z }, obj, g, 1.0 } end
  local face = { fx, fy, fz }
  w[1] = { { init_ee[1], init_ee[2], init_ee[3] }, face, g, 1.0 }
  w[2] = { { fx, fy - ahead - 0.06, init_ee[3] }, face, g, 1.0 }
  add(fy - ahead - 0.06, face)
  add(fy - ahead - 0.005, face)
  for _ = 1, 3 do add(fy - ahead + press, { fx, fy + press, fz }) end
  return w
end
