-- Reference program for metaworld/disassemble (plays the LLM's part offline).
-- Grip the nut's handle close to the ring (0.05 m from obj towards the ring, where the claws still
-- clear it), so that the ring's weight turns the nut little between the pads, and wait for the
-- grip; lift straight up, easing in and then at 5 mm per step so that the ring slides up the peg
-- without catching, until obj is 2 cm above the goal, and hold it there.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 2 cm handle at about 0.78.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local inward = 0.05
  local hx, hy, hz = init_obj[1] - inward, init_obj[2], init_obj[3]
  local grip_dz = 0.005
  local top = goal[3] + 0.02 + grip_dz            -- ee with obj 2 cm above the goal
  local g = { goal[1], goal[2], goal[3] }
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
  for _, dz in ipairs({ 0.002, 0.004 }) do                 -- ease into the lift
    z = z + dz
    add(hx, hy, z, 1.0)
  end
  while z < top do
    z = math.min(top, z + 0.005)
    add(hx, hy, z, 1.0)
  end
  for _ = 1, 3 do add(hx, hy, top, 1.0) end
  return w
end
