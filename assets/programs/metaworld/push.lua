-- Reference program for metaworld/push (plays the LLM's part offline).
-- Hover over the puck, lower the open claws around it, close them, slide the puck along the
-- table to the goal and hold it there.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 4 cm puck at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local px, py, pz = init_obj[1], init_obj[2], init_obj[3]
  local grip_z = math.max(0.025, pz + 0.005)  -- pads around the puck's middle, claws clear of the table
  local hover_z = pz + 0.10
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj, g, grip }
  end
  local puck = { px, py, pz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, puck)
  add(px, py, hover_z, 0.0, puck)
  add(px, py, grip_z, 0.0, puck)
  for _ = 1, 2 do add(px, py, grip_z, 1.0, puck) end      -- close, let the grip settle
  add(goal[1], goal[2], grip_z, 1.0, { goal[1], goal[2], pz })
  for _ = 1, 3 do add(goal[1], goal[2], grip_z, 1.0, { goal[1], goal[2], pz }) end
  return w
end
