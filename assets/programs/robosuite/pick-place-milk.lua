-- Reference program for robosuite/pick-place-milk (plays the LLM's part offline).
-- Hover over the milk, descend with the gripper open until the pads are around its middle, close
-- and wait while the grip settles, lift it (easing in) until its bottom clears the bin walls,
-- carry it over the target quadrant's centre (goal), lower it to 1 cm above bin2's floor, open,
-- and rise so that the gripper lets go of it.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp to the release; the pads stop on the milk (0.046 m across the
-- fingers) at about 0.43.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local floor = 0.8
  local ox, oy, oz = init_obj[1], init_obj[2], init_obj[3]
  local top = floor + 2 * (oz - floor)   -- the object stands on bin1's floor
  -- pads (ee - 0.01 .. ee + 0.04) around the middle, the palm (from ee + 0.048) above the top
  local grasp_z = math.max(0.815, oz - 0.015, top - 0.045)
  local carry_z = grasp_z + 0.11                    -- the object's bottom 0.11 m up, over the walls
  local hover_z = math.max(carry_z, top + 0.03)     -- finger tips clear of the object's top
  local place_z = grasp_z + 0.01
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local obj0 = { ox, oy, oz }
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z + 0.015 }, g, grip }
  end
  add(init_ee[1], init_ee[2], math.max(init_ee[3], hover_z), 0.0, obj0)
  add(ox, oy, hover_z, 0.0, obj0)
  add(ox, oy, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(ox, oy, grasp_z, 1.0, obj0) end   -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do   -- ease into the lift
    z = z + dz
    add(ox, oy, z, 1.0)
  end
  add(ox, oy, carry_z, 1.0)
  add(goal[1], goal[2], carry_z, 1.0)
  add(goal[1], goal[2], place_z, 1.0)
  for _ = 1, 2 do add(goal[1], goal[2], place_z, 0.0, g) end   -- open: let go
  add(goal[1], goal[2], place_z + 0.08, 0.0, g)                 -- rise away from it
  add(goal[1], goal[2], place_z + 0.08, 0.0, g)
  return w
end
