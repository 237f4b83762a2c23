-- Reference program for metaworld/shelf-place (plays the LLM's part offline).
-- Come down over the block with the gripper open, close and wait while the grip settles, lift it
-- straight up (easing in) to ee z 0.31, where its bottom clears the shelf's middle board (0.25),
-- carry it in from the front to over the goal, lower it onto the board and hold it there.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 4 cm block at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local bx, by, bz = init_obj[1], init_obj[2], init_obj[3]
  local grasp_z = math.max(0.025, bz + 0.005)   -- pads around the block's middle
  local carry_z = 0.31
  local rest_z = goal[3] - 0.03 + 0.005         -- the block resting on the board
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z - 0.005 }, g, grip }
  end
  local obj0 = { bx, by, bz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(bx, by, bz + 0.10, 0.0, obj0)
  add(bx, by, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(bx, by, grasp_z, 1.0, obj0) end    -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do   -- ease into the lift
    z = z + dz
    add(bx, by, z, 1.0)
  end
  add(bx, by, z + 0.03, 1.0)
  add(goal[1], goal[2] - 0.15, carry_z, 1.0)             -- up and forward at once
  add(goal[1], goal[2], carry_z, 1.0)
  for _ = 1, 5 do add(goal[1], goal[2], rest_z, 1.0) end
  return w
end
