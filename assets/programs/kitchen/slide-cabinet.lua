-- Reference program for kitchen/slide-cabinet (plays the LLM's part offline).
-- Close the fingers, come down just left of the handle block, and push it along +x by 0.32 m.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local hx, hy, hz = init_obj[1], init_obj[2], init_obj[3]
  local side = 0.036                  -- half the handle 0.012 + half the finger block + clearance
  local push = 0.32
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, obj) w[#w + 1] = { { x, y, z }, obj, g, 1.0 } end
  local h0 = { hx, hy, hz }
  add(init_ee[1], init_ee[2], init_ee[3], h0)
  add(hx - side, hy, hz + 0.1, h0)
  add(hx - side, hy, hz, h0)
  add(hx - side + push, hy, hz, { hx + push, hy, hz })
  return w
end
