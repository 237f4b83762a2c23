-- Reference program for metaworld/peg-insert-side (plays the LLM's part offline).
-- Grip the peg across its width at its centre (so that it hangs level) and wait for the grip,
-- lift it, carry it to the +x side of the block's tunnel with its centre at the tunnel's height,
-- then push it in along -x until its head is at the goal.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 3 cm peg at about 0.6.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local cx, cy, cz = init_obj[1] - 0.03, init_obj[2], init_obj[3] - 0.01   -- the peg's centre
  local head_dx = 0.1                      -- the head, along -x from the centre
  local grip_dz = 0.01                     -- ee above the peg's centre while gripping
  local gx, gy, gz = goal[1], goal[2], goal[3]
  local g = { gx, gy, gz }
  local w = {}
  -- obj follows the grip: 0.03 m along +x from the centre, 0.01 m up; the centre is grip_dz below ee
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x + 0.03, y, z - grip_dz + 0.01 }, g, grip }
  end
  local obj0 = { init_obj[1], init_obj[2], init_obj[3] }
  local grasp_z = math.max(0.025, cz + grip_dz)
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(cx, cy, cz + 0.10, 0.0, obj0)
  add(cx, cy, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(cx, cy, grasp_z, 1.0, obj0) end   -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do  -- ease into the lift
    z = z + dz
    add(cx, cy, z, 1.0)
  end
  local carry_z = gz + grip_dz             -- the peg's centre at the tunnel's height
  local in_x = gx + head_dx                -- ee x with the head at the goal
  add(cx, cy, carry_z + 0.03, 1.0)
  add(in_x + 0.09, gy, carry_z + 0.03, 1.0)    -- the head 2.4 cm outside the mouth
  add(in_x + 0.09, gy, carry_z, 1.0)
  for k = 1, 9 do add(in_x + 0.09 - 0.01 * k, gy, carry_z, 1.0) end    -- in at 1 cm per step
  for _ = 1, 3 do add(in_x, gy, carry_z, 1.0) end
  return w
end
