-- Reference program for metaworld/push-back (plays the LLM's part offline).
-- Hover over the block, lower the open claws around it, close them, lift it 4 mm (so that
-- the heavy block's friction with the table does not twist it in the pads), bring it back
-- towards the robot to the goal and hold it there.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 4 cm block at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local bx, by, bz = init_obj[1], init_obj[2], init_obj[3]
  local grip_z = math.max(0.025, bz + 0.005)   -- pads around the block's middle
  local lift = 0.004
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj) w[#w + 1] = { { x, y, z }, obj, g, grip } end
  local block = { bx, by, bz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, block)
  add(bx, by, bz + 0.10, 0.0, block)
  add(bx, by, grip_z, 0.0, block)
  for _ = 1, 3 do add(bx, by, grip_z, 1.0, block) end    -- close, let the grip settle
  if lift > 0 then add(bx, by, grip_z + lift, 1.0, block) end
  local at_goal = { goal[1], goal[2], bz + lift }
  add(goal[1], goal[2], grip_z + lift, 1.0, at_goal)
  for _ = 1, 3 do add(goal[1], goal[2], grip_z + lift, 1.0, at_goal) end
  return w
end
