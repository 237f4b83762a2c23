-- Reference program for metaworld/pick-place-wall (plays the LLM's part offline).
-- Grasp the puck as in pick-place, lift it straight up until it clears the 0.12 m wall, carry it
-- over the wall at that height, then lower it onto the goal and hold it there.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 4 cm puck at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local px, py, pz = init_obj[1], init_obj[2], init_obj[3]
  local grasp_z = math.max(0.025, pz + 0.005)   -- pads around the puck's middle
  local hover_z = pz + 0.10
  -- the puck hangs 0.025 m below ee: keep its bottom 3 cm above the wall's top (0.12)
  local carry_z = math.max(0.175, goal[3])
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z - 0.005 }, g, grip }
  end
  local obj0 = { px, py, pz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(px, py, hover_z, 0.0, obj0)
  add(px, py, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(px, py, grasp_z, 1.0, obj0) end    -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do   -- ease into the lift
    z = z + dz
    add(px, py, z, 1.0)
  end
  add(px, py, carry_z, 1.0)                               -- clear the wall first
  add(goal[1], goal[2], carry_z, 1.0)                     -- over it
  local gz = goal[3] + 0.005
  for _ = 1, 5 do add(goal[1], goal[2], gz, 1.0) end     -- lower onto the goal and hold
  return w
end
