-- Reference program for metaworld/assembly (plays the LLM's part offline).
-- Grip the nut's handle close to the ring (0.05 m from obj towards the ring, where the claws
-- still clear it), so that the ring's weight turns the nut little between the pads, and wait
-- for the grip; lift the nut until the ring clears the peg's top, carry it so that the ring's
-- centre (0.08 m along -x from the grip) is over the peg, lower it straight down around the
-- peg and let go.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp to the release; the pads stop on the nut's 2 cm handle at
-- about 0.78.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local inward = 0.05                            -- grip this far from obj towards the ring
  local hx, hy, hz = init_obj[1] - inward, init_obj[2], init_obj[3]
  local px, py, pz = goal[1], goal[2], goal[3]   -- the peg's top
  local grip_dz = 0.005                          -- ee above the handle's axis
  local arm = 0.13 - inward                      -- grip to the nut's centre, along -x
  local carry_z = pz + 0.08                      -- the ring's bottom 0.024 m below ee
  local g = { px, py, pz }
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x + inward, y, z - grip_dz }, g, grip }
  end
  local obj0 = { init_obj[1], hy, hz }
  local grasp_z = math.max(0.025, hz + grip_dz)
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(hx, hy, hz + 0.10, 0.0, obj0)
  add(hx, hy, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(hx, hy, grasp_z, 1.0, obj0) end     -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do   -- ease into the lift
    z = z + dz
    add(hx, hy, z, 1.0)
  end
  add(hx, hy, carry_z, 1.0)
  local ex, ey = px + arm, py                    -- the ring's centre over the peg
  add(ex, ey, carry_z, 1.0)
  for _ = 1, 2 do add(ex, ey, carry_z, 1.0) end            -- settle over the peg
  -- straight down, slowly, until the ring's centre is 6 cm below the peg's top
  local down = pz - 0.06 + grip_dz
  for k = 1, 14 do add(ex, ey, carry_z + (down - carry_z) * k / 14, 1.0) end
  for _ = 1, 3 do add(ex, ey, down, 0.0, g) end            -- let go
  return w
end
