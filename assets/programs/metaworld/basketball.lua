-- Reference program for metaworld/basketball (plays the LLM's part offline).
-- Come down on the ball, close the claws on its middle and wait for the grip, lift it straight up
-- until it clears the backboard's top, carry it over the rim's centre (the goal) and lower it
-- into the rim.
-- The hand is bulky: its palm spans y +-0.065 m from 0.035 to 0.105 m above ee. When the rim is
-- close ahead of the ball (within 0.16 m), the hand comes down 8 mm short of the ball's centre
-- (the open claws clear the 6 cm ball by 1.1 cm on each side, and closing centres it between
-- them), and with the ball held it first backs away 6 cm low over the table before rising past
-- the rim's height.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp to the release; the pads stop on the 6 cm ball at about 0.28.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local bx, by, bz = init_obj[1], init_obj[2], init_obj[3]
  local gx, gy, gz = goal[1], goal[2], goal[3]
  local grasp_z = math.max(0.025, bz)       -- pads at the ball's equator
  local low_z = 0.06                        -- the held ball clear of the table
  local carry_z = 0.42                      -- the held ball clears the board's top (0.36)
  local near_rim = math.sqrt((bx - gx) ^ 2 + (by - gy) ^ 2) < 0.16
  local hy = near_rim and by - 0.008 or by  -- where the hand grips the ball
  local g = { gx, gy, gz }
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z }, g, grip }
  end
  local obj0 = { bx, by, bz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(bx, hy, bz + 0.10, 0.0, obj0)
  add(bx, hy, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(bx, hy, grasp_z, 1.0, obj0) end   -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do  -- ease into the lift
    z = z + dz
    add(bx, hy, z, 1.0)
  end
  if near_rim then                                      -- back away from the rim, low
    add(bx, hy, low_z, 1.0)
    hy = hy - 0.06
    add(bx, hy, low_z, 1.0)
  end
  add(bx, hy, carry_z, 1.0)                             -- straight up
  add(gx, gy, carry_z, 1.0)                             -- over the rim
  for _ = 1, 4 do add(gx, gy, gz + 0.05, 1.0) end       -- the ball down into the rim
  for _ = 1, 3 do add(gx, gy, gz + 0.05, 0.0, g) end    -- let go
  return w
end
