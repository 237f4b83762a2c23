-- Reference program for metaworld/bin-picking (plays the LLM's part offline).
-- Come down over the cube in bin A with the claws open (ee y kept clear of the bin's near and far
-- walls), close on its upper half and wait for the grip, lift it over the walls, carry it over
-- bin B, lower it and let go.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp to the release; the pads stop on the 4 cm cube at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local cx, cy, cz = init_obj[1], init_obj[2], init_obj[3]
  local gy = math.min(math.max(cy, 0.665), 0.735)  -- open claws clear the bin walls
  local grasp_z = 0.045                             -- lowest ee: the pads hold the upper half
  local carry_z = 0.15                              -- the held cube clears the 0.06 m walls
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z - 0.021 }, g, grip }
  end
  local obj0 = { cx, cy, cz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(cx, gy, carry_z, 0.0, obj0)
  add(cx, gy, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(cx, gy, grasp_z, 1.0, obj0) end     -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do   -- ease into the lift
    z = z + dz
    add(cx, gy, z, 1.0)
  end
  add(cx, gy, carry_z, 1.0)                                -- out of bin A
  add(goal[1], goal[2], carry_z, 1.0)                      -- over bin B
  add(goal[1], goal[2], grasp_z + 0.01, 1.0)               -- lower it into bin B
  for _ = 1, 3 do add(goal[1], goal[2], grasp_z + 0.01, 0.0, g) end   -- let go
  add(goal[1], goal[2], carry_z, 0.0, g)
  return w
end
