-- Reference program for robosuite/stack (plays the LLM's part offline).
-- Grip the red cube as lift does (pads around its middle, wait while the grip settles, ease into
-- the lift), the fingers only part open on the way down, raise it 4 cm higher than it will sit on the green cube, carry it over the green
-- cube, lower it until its bottom is 4 mm above the green cube's top, open and wait while it
-- settles, then rise clear of it.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp to the release; the pads stop on the 4 cm cube at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local cx, cy, cz = init_obj[1], init_obj[2], init_obj[3]
  local gx, gy, gz = goal[1], goal[2], goal[3]   -- the red cube's centre when stacked
  local grasp_dz = 0.002                   -- ee above the red cube's centre while gripped
  local grasp_z = math.max(0.815, cz + grasp_dz)
  local carry_z = gz + grasp_dz + 0.04
  local place_z = gz + grasp_dz + 0.004
  local g = { gx, gy, gz }
  -- The fingers open only part way on the descent: fully open they reach 2 cm past the red cube
  -- on either side (along y), and the green cube may stand that close.
  local ajar = 0.3
  local w = {}
  local obj0 = { cx, cy, cz }
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z - grasp_dz }, g, grip }
  end
  add(init_ee[1], init_ee[2], init_ee[3], ajar, obj0)
  add(cx, cy, cz + 0.10, ajar, obj0)
  add(cx, cy, grasp_z, ajar, obj0)
  for _ = 1, 3 do add(cx, cy, grasp_z, 1.0, obj0) end   -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do   -- ease into the lift
    z = z + dz
    add(cx, cy, z, 1.0)
  end
  add(cx, cy, carry_z, 1.0)
  add(gx, gy, carry_z, 1.0)
  add(gx, gy, place_z, 1.0)
  local placed = { gx, gy, gz }
  for _ = 1, 3 do add(gx, gy, place_z, 0.0, placed) end   -- open: the cube settles on the green one
  add(gx, gy, place_z + 0.06, 0.0, placed)
  return w
end
