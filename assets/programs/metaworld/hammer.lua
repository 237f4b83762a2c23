-- Reference program for metaworld/hammer (plays the LLM's part offline).
-- Grip the hammer's handle at its centre of mass (0.047 m along +x from obj, so that the head's
-- weight does not turn it in the pads) and wait for the grip, lift it, bring the head (0.16 m
-- along +x from obj, striking face 0.04 m towards +y) in line with the nail in front of its
-- head, then push along +y: the head drives the nail 0.1 m into the box.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 4 cm handle at about 0.53.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local com_dx = 0.047                     -- the hammer's centre of mass, along +x from obj
  local hx, hy, hz = init_obj[1] + com_dx, init_obj[2], init_obj[3]
  local nx, ny, nz = goal[1], goal[2], goal[3]   -- the nail head's face
  local grasp_z = math.max(0.025, hz + 0.005)
  local g = { nx, ny, nz }
  local head_dx, face_dy = 0.16 - com_dx, 0.04   -- the head's face from the grip
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x - com_dx, y, z - 0.005 }, g, grip }
  end
  local obj0 = { init_obj[1], hy, hz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(hx, hy, hz + 0.10, 0.0, obj0)
  add(hx, hy, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(hx, hy, grasp_z, 1.0, obj0) end   -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do  -- ease into the lift
    z = z + dz
    add(hx, hy, z, 1.0)
  end
  local ex = nx - head_dx                  -- the head in line with the nail
  local ez = nz + 0.005                    -- the head's centre level with the nail
  local ready_y = ny - face_dy - 0.05      -- the face 5 cm short of the nail head
  add(hx, hy, 0.16, 1.0)
  add(ex, ready_y, 0.16, 1.0)
  add(ex, ready_y, ez, 1.0)
  add(ex, ny - face_dy, ez, 1.0)           -- touch the nail head
  -- drive it in slowly (3 mm per step), 0.1 m and a little more
  for k = 1, 37 do add(ex, ny - face_dy + 0.003 * k, ez, 1.0) end
  for _ = 1, 5 do add(ex, ny - face_dy + 0.111, ez, 1.0) end
  return w
end
