-- Reference program for kitchen/hinge-cabinet (plays the LLM's part offline).
-- The right door's vertical hinge is at (0.54, -0.25); the pin on top of the door is 0.2 m from
-- it. Close the fingers, go above the point just behind the pin (over the cabinet's top), lower
-- the fingertips there, and carry that point along its circle about the hinge to 1.52 rad: the
-- fingertips drag the pin and the door swings open towards the robot. The left door stays shut.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local cx, cy = 0.54, -0.25
  local r = math.sqrt((init_obj[1] - cx) ^ 2 + (init_obj[2] - cy) ^ 2)
  local phi0 = math.atan(init_obj[2] - cy, init_obj[1] - cx)
  local behind = 0.03
  local z = init_obj[3] + 0.005       -- fingertips 1.5 cm above the cabinet's top
  local turn, steps = 1.52, 24        -- the right door opens for positive angles
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function at(a)
    local phi = phi0 + a
    local px, py = cx + r * math.cos(phi), cy + r * math.sin(phi)
    return px + behind * math.sin(phi), py - behind * math.cos(phi), px, py
  end
  local function add(x, y, zz, obj) w[#w + 1] = { { x, y, zz }, obj, g, 1.0 } end
  local pin0 = { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], pin0)
  local x0, y0 = at(0)
  add(x0, y0, z + 0.08, pin0)
  add(x0, y0, z, pin0)
  for i = 1, steps do
    local x, y, px, py = at(turn * i / steps)
    add(x, y, z, { px, py, init_obj[3] })
  end
  return w
end
