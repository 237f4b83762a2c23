-- Reference program for metaworld/door-lock (plays the LLM's part offline).
-- The lever's pin is at obj - (0.09, -0.015, 0.01). Close the claws, go above the lever 0.04 m
-- from the pin (the palm then stays clear of the pin), lower onto the lever's top and keep pushing
-- straight down: the lever turns down and its tip ends near the goal.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local px, py, pz = init_obj[1] - 0.09, init_obj[2] + 0.015, init_obj[3] - 0.01   -- pin
  local x = px + 0.04
  local top = pz + 0.01               -- the lever's top face
  local below = 0.015                 -- the closed claws reach 0.015 m below ee
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(xx, y, z, obj) w[#w + 1] = { { xx, y, z }, obj, g, 1.0 } end
  local tip0 = { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], tip0)
  add(x, py, top + below + 0.09, tip0)
  add(x, py, top + below + 0.003, tip0)
  for _ = 1, 3 do add(x, py, pz - 0.08, { goal[1], goal[2], goal[3] + 0.01 }) end
  return w
end
