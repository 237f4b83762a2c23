-- Reference program for metaworld/pick-place (plays the LLM's part offline).
-- Hover over the puck, descend with the gripper open, close and wait while the grip settles,
-- lift straight up (easing in, so the puck is not jerked out of the pads), carry it to the goal
-- and hold it there.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 4 cm puck at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local px, py, pz = init_obj[1], init_obj[2], init_obj[3]
  local grasp_z = math.max(0.025, pz + 0.005)   -- pads around the puck's middle
  local hover_z = pz + 0.10
  local carry_z = math.max(pz + 0.105, goal[3])   -- the puck itself rises 10 cm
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
  add(px, py, carry_z, 1.0)
  add(goal[1], goal[2], carry_z, 1.0)
  local gz = goal[3] + 0.005
  for _ = 1, 5 do add(goal[1], goal[2], gz, 1.0) end     -- lower onto the goal and hold
  return w
end
