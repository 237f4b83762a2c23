-- Reference program for kitchen/microwave (plays the LLM's part offline).
-- The door's vertical hinge is at (-0.7738, 0.338); the pin on top of its free edge is 0.34 m
-- from it. Go above the pin with the fingers open, lower them around it, close them on it, and
-- carry it along its circle about the hinge to -0.9 rad: the door swings open towards the robot.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the fingers stop on the 2 cm pin at about 0.7.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local cx, cy = -0.7738, 0.338
  local r = math.sqrt((init_obj[1] - cx) ^ 2 + (init_obj[2] - cy) ^ 2)
  local phi0 = math.atan(init_obj[2] - cy, init_obj[1] - cx)
  local z = init_obj[3] + 0.005       -- fingertips 1.5 cm above the microwave's top
  local turn, steps = -0.9, 18        -- the door opens for negative angles
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function at(a)
    local phi = phi0 + a
    return cx + r * math.cos(phi), cy + r * math.sin(phi)
  end
  local function add(x, y, zz, grip, obj) w[#w + 1] = { { x, y, zz }, obj, g, grip } end
  local pin0 = { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, pin0)
  add(init_obj[1], init_obj[2], z + 0.08, 0.0, pin0)
  add(init_obj[1], init_obj[2], z, 0.0, pin0)
  for _ = 1, 3 do add(init_obj[1], init_obj[2], z, 1.0, pin0) end    -- close on the pin
  for i = 1, steps do
    local x, y = at(turn * i / steps)
    add(x, y, z, 1.0, { x, y, init_obj[3] })
  end
  return w
end
