-- Reference program for robosuite/nut-assembly-round (plays the LLM's part offline).
-- obj is the grip point on the nut's handle and goal where that point is once the nut rests
-- round its peg (the nut keeps its yaw in the hand, so carrying obj to goal seats it). Come down
-- over obj with the fingers open, close on the handle and wait while the grip settles, lift the
-- nut (easing in) until its bottom clears the pegs' tops, carry obj over goal, lower the nut
-- straight down round the peg to 1 cm above the table, open, and rise.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp to the release; the pads stop on the 0.032 m handle at
-- about 0.6.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local grip_dz = 0.005                  -- ee above obj while gripped (finger tips 5 mm above the table)
  local carry_z = 0.995                  -- ee while carrying: the nut's bottom 3 cm above the pegs' tops
  local ox, oy, oz = init_obj[1], init_obj[2], init_obj[3]
  local gx, gy, gz = goal[1], goal[2], goal[3]
  local grasp_z = math.max(0.835, oz + grip_dz)
  local place_z = gz + grip_dz + 0.01    -- the nut 1 cm above the table, round the peg
  local g = { gx, gy, gz }
  local w = {}
  local obj0 = { ox, oy, oz }
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z - grip_dz }, g, grip }
  end
  add(init_ee[1], init_ee[2], math.max(init_ee[3], carry_z), 0.0, obj0)
  add(ox, oy, carry_z, 0.0, obj0)
  add(ox, oy, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(ox, oy, grasp_z, 1.0, obj0) end   -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do   -- ease into the lift
    z = z + dz
    add(ox, oy, z, 1.0)
  end
  add(ox, oy, carry_z, 1.0)
  add(gx, gy, carry_z, 1.0)
  for _ = 1, 2 do add(gx, gy, carry_z, 1.0) end   -- settle over the peg
  add(gx, gy, place_z, 1.0)                       -- straight down round the peg
  for _ = 1, 2 do add(gx, gy, place_z, 0.0, g) end   -- open: let go
  add(gx, gy, place_z + 0.08, 0.0, g)                 -- rise away from it
  return w
end
