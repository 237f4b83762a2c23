-- Reference program for robosuite/lift (plays the LLM's part offline).
-- Hover over the cube, descend with the gripper open until the pads are around the cube's
-- middle, close and wait while the grip settles, then lift straight up (easing in, so the cube
-- is not jerked out of the pads) to 0.1 m above the table and hold it there.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 4.2 cm cube at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local cx, cy, cz = init_obj[1], init_obj[2], init_obj[3]
  local grasp_z = math.max(0.815, cz + 0.002)
  local hover_z = cz + 0.10
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local obj0 = { cx, cy, cz }
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z - 0.002 }, g, grip }
  end
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(cx, cy, hover_z, 0.0, obj0)
  add(cx, cy, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(cx, cy, grasp_z, 1.0, obj0) end   -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do   -- ease into the lift
    z = z + dz
    add(cx, cy, z, 1.0)
  end
  add(cx, cy, grasp_z + 0.10, 1.0)
  for _ = 1, 3 do add(cx, cy, grasp_z + 0.10, 1.0) end
  return w
end
