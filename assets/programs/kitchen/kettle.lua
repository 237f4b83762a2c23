-- Reference program for kitchen/kettle (plays the LLM's part offline).
-- The kettle slides on the stove slab. Close the fingers, come down well behind it (on the side
-- away from the goal: the hand above the fingertips may lean over the pot), move in low against
-- the pot, and push it 0.32 m towards the goal burner.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local dx, dy = goal[1] - init_obj[1], goal[2] - init_obj[2]
  local n = math.sqrt(dx * dx + dy * dy)
  dx, dy = dx / n, dy / n
  local back = 0.086                  -- pot radius 0.07 + half the finger block + clearance
  local push = 0.32
  local z = init_obj[3] + 0.029       -- fingertips 1.9 cm above the slab
  local sx, sy = init_obj[1] - back * dx, init_obj[2] - back * dy
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, zz, obj) w[#w + 1] = { { x, y, zz }, obj, g, 1.0 } end
  local k0 = { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], k0)
  local far = 0.12                    -- where to come down, further behind
  add(sx - far * dx, sy - far * dy, z + 0.15, k0)
  add(sx - far * dx, sy - far * dy, z, k0)
  add(sx, sy, z, k0)
  add(sx + push * dx, sy + push * dy, z, { init_obj[1] + push * dx, init_obj[2] + push * dy, init_obj[3] })
  return w
end
