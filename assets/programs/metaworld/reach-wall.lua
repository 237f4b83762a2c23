-- Reference program for metaworld/reach-wall (plays the LLM's part offline).
-- Cross the wall (top at z = 0.12; the gripper reaches 0.015 m below ee) high enough, arrive above
-- the goal, then go down to it and stay there.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local over_z = math.max(0.2, goal[3], init_ee[3])
  local obj = { init_obj[1], init_obj[2], init_obj[3] }
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z) w[#w + 1] = { { x, y, z }, obj, g, 0.0 } end
  add(init_ee[1], init_ee[2], init_ee[3])
  add(init_ee[1], init_ee[2], over_z)
  add(goal[1], goal[2], over_z)
  for _ = 1, 3 do add(goal[1], goal[2], goal[3]) end
  return w
end
