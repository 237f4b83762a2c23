-- Reference program for metaworld/box-close (plays the LLM's part offline).
-- Come down on the lid's handle with the claws open, close on the bar and wait for the grip,
-- lift the lid clear of the box's walls, carry it over the box, lower it onto the box (the goal
-- is where obj is when the lid closes the box) and let go.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp to the release; the pads stop on the 2 cm bar at about 0.78.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local lx, ly, lz = init_obj[1], init_obj[2], init_obj[3]
  local gx, gy, gz = goal[1], goal[2], goal[3]
  local grip_dz = 0.02                       -- ee above obj: pads on the bar
  local carry_z = 0.22                       -- the plate hangs 4 cm below ee; walls are 0.113
  local g = { gx, gy, gz }
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z - grip_dz }, g, grip }
  end
  local obj0 = { lx, ly, lz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(lx, ly, lz + 0.12, 0.0, obj0)
  add(lx, ly, lz + grip_dz, 0.0, obj0)
  for _ = 1, 3 do add(lx, ly, lz + grip_dz, 1.0, obj0) end   -- close, let the grip settle
  local z = lz + grip_dz
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do      -- ease into the lift
    z = z + dz
    add(lx, ly, z, 1.0)
  end
  add(lx, ly, carry_z, 1.0)
  add(gx, gy, carry_z, 1.0)                                  -- over the box
  for _ = 1, 4 do add(gx, gy, gz + grip_dz + 0.005, 1.0) end  -- down onto the walls
  for _ = 1, 3 do add(gx, gy, gz + grip_dz + 0.005, 0.0, g) end
  return w
end
