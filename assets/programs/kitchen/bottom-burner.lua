-- Reference program for kitchen/bottom-burner (plays the LLM's part offline).
-- The knob turns about a vertical axis 4 cm on the +x side of obj (the -x end of its fin).
-- Close the fingers, come down on the fin's -y side near that end, and push along the circle
-- about the knob's axis through -1.05 rad: the end swings towards +y and the knob turns.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ax, ay = init_obj[1] + 0.04, init_obj[2]
  local z = init_obj[3] + 0.005
  local rx, ry = -0.035, -0.024       -- ee from the axis in the fin's frame
  local turn, steps = -1.05, 12
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function at(a)
    local c, s = math.cos(a), math.sin(a)
    return ax + rx * c - ry * s, ay + rx * s + ry * c, ax - 0.04 * c, ay - 0.04 * s
  end
  local function add(x, y, zz, obj) w[#w + 1] = { { x, y, zz }, obj, g, 1.0 } end
  local tip0 = { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], tip0)
  local x0, y0 = at(0)
  add(x0, y0, z + 0.1, tip0)
  add(x0, y0, z, tip0)
  for i = 1, steps do
    local x, y, ox, oy = at(turn * i / steps)
    add(x, y, z, { ox, oy, init_obj[3] })
  end
  return w
end
