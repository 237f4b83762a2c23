-- Reference program for metaworld/reach (plays the LLM's part offline).
-- Move the tool centre point from where it starts straight to the goal and stay there.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local waypoints = {}
  local steps = 4
  for i = 0, steps do
    local t = i / steps
    local ee = {
      init_ee[1] + t * (goal[1] - init_ee[1]),
      init_ee[2] + t * (goal[2] - init_ee[2]),
      init_ee[3] + t * (goal[3] - init_ee[3]),
    }
    waypoints[#waypoints + 1] = { ee, { init_obj[1], init_obj[2], init_obj[3] },
                                  { goal[1], goal[2], goal[3] }, 0.0 }
  end
  return waypoints
end
