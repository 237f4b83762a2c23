-- Reference program for kitchen/light-switch (plays the LLM's part offline).
-- The lever is hinged about x at its foot, 7 cm below obj (its tip). Close the fingers, come
-- down 5 cm behind the lever's -y side (the hand above the fingertips may lean over it), move in
-- against it near its top, and push along the circle about the foot's axis through -0.75 rad
-- (the lever stops at -0.7): its top tips towards +y and the light comes on.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local fx, fy, fz = init_obj[1], init_obj[2], init_obj[3] - 0.07   -- the foot
  local off, up = -0.025, 0.06        -- ee from the foot in the lever's frame (y, z)
  local turn, steps = -0.75, 10
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function at(a)
    local c, s = math.cos(a), math.sin(a)
    return fy + off * c - up * s, fz + off * s + up * c, fy - 0.07 * s, fz + 0.07 * c
  end
  local function add(y, z, obj) w[#w + 1] = { { fx, y, z }, obj, g, 1.0 } end
  local tip0 = { init_obj[1], init_obj[2], init_obj[3] }
  w[1] = { { init_ee[1], init_ee[2], init_ee[3] }, tip0, g, 1.0 }
  local y0, z0 = at(0)
  add(y0 - 0.05, z0 + 0.1, tip0)
  add(y0 - 0.05, z0, tip0)
  add(y0, z0, tip0)
  for i = 1, steps do
    local y, z, ty, tz = at(turn * i / steps)
    add(y, z, { fx, ty, tz })
  end
  return w
end
