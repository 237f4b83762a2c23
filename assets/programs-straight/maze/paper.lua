-- The straight-line program of the paper's Fig. 1a for maze/paper: what a world model writes when
-- it does not use the map. It goes from the agent straight to the goal and runs into the obstacle
-- cells (1, 2) and (2, 2) in front of the start. Without feedback the agent stays there; with
-- feedback/fcl and replan/ompl the sweep finds the collision before execution and OMPL detours
-- round it (docs/maze.md). Used with --set world_model.programs=assets/programs-straight.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local z = init_ee[3]
  local g = { goal[1], goal[2], goal[3] }
  return {
    { { init_ee[1], init_ee[2], z }, { init_ee[1], init_ee[2], z }, g, 0.0 },
    { { goal[1], goal[2], z }, { goal[1], goal[2], z }, g, 0.0 },
  }
end
