-- Reference program for metaworld/hand-insert (plays the LLM's part offline).
-- Grasp the box, lift it, carry it over the goal (which lies in the hole, below the table's
-- surface), lower it into the hole onto the goal and let go.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp to the release; the pads stop on the 4 cm box at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local bx, by, bz = init_obj[1], init_obj[2], init_obj[3]
  local grasp_z = math.max(0.025, bz + 0.005)   -- pads around the box's middle
  local carry_z = bz + 0.10
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z - 0.005 }, g, grip }
  end
  local obj0 = { bx, by, bz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(bx, by, carry_z, 0.0, obj0)
  add(bx, by, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(bx, by, grasp_z, 1.0, obj0) end    -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do   -- ease into the lift
    z = z + dz
    add(bx, by, z, 1.0)
  end
  add(bx, by, carry_z, 1.0)
  add(goal[1], goal[2], carry_z, 1.0)                     -- over the hole
  local insert_z = goal[3] + 0.008                        -- the box just above the pocket floor
  add(goal[1], goal[2], insert_z, 1.0)                    -- down into the hole
  for _ = 1, 3 do add(goal[1], goal[2], insert_z, 0.0, g) end   -- let go
  add(goal[1], goal[2], carry_z, 0.0, g)
  return w
end
