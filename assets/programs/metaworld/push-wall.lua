-- Reference program for metaworld/push-wall (plays the LLM's part offline).
-- Grip the puck as in push, then slide it around the wall's -x end (the wall spans x [-0.02,
-- 0.22], y [0.74, 0.76]): sideways to x = -0.08, forward until the palm (y +-0.065 around ee) is
-- past the wall, then to the goal.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local px, py, pz = init_obj[1], init_obj[2], init_obj[3]
  local grip_z = math.max(0.025, pz + 0.005)
  local hover_z = pz + 0.10
  local wall_x_min, wall_y_max = -0.02, 0.76
  local side_x = math.min(px, wall_x_min - 0.06)   -- puck radius 0.02 + palm half-width 0.025 + 1.5 cm
  local past_y = math.max(goal[2], wall_y_max + 0.08)
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip)
    w[#w + 1] = { { x, y, z }, { x, y, pz }, g, grip }
  end
  add(init_ee[1], init_ee[2], init_ee[3], 0.0)
  add(px, py, hover_z, 0.0)
  add(px, py, grip_z, 0.0)
  for _ = 1, 2 do add(px, py, grip_z, 1.0) end      -- close and let the grip settle
  -- Sideways the pads hold the puck only by friction across their faces: slide at 0.4 cm per
  -- step (one waypoint per step) so that the puck does not tip about the line between the pads.
  local n = math.max(1, math.ceil(math.abs(px - side_x) / 0.004))
  for i = 1, n do add(px + (side_x - px) * i / n, py, grip_z, 1.0) end
  add(side_x, past_y, grip_z, 1.0)
  for _ = 1, 4 do add(goal[1], goal[2], grip_z, 1.0) end
  return w
end
