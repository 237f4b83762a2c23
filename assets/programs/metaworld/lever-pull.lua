-- Reference program for metaworld/lever-pull (plays the LLM's part offline).
-- The lever's axis is at goal - (0, 0, 0.2). Close the claws, come in low in front of the ball,
-- bring the top of the palm under it with the ball against the front of the wrist, and carry
-- the hand round the circle about the lever's axis with the ball until the lever points up.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ax, ay, az = goal[1], goal[2], goal[3] - 0.2   -- the lever's axis
  local dy, dz = -0.062, -0.135        -- ee from the ball
  local steps = 20
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function ball(a) return { ax, ay - 0.2 * math.cos(a), az + 0.2 * math.sin(a) } end
  local function add(x, y, z, obj) w[#w + 1] = { { x, y, z }, obj, g, 1.0 } end
  local b0 = ball(0)
  add(init_ee[1], init_ee[2], init_ee[3], b0)
  add(ax, math.max(b0[2] + dy - 0.06, 0.41), b0[3] + dz - 0.005, b0)  -- the workspace starts at y 0.4
  add(ax, b0[2] + dy, b0[3] + dz - 0.005, b0)
  for i = 1, steps do
    local a = 1.65 * i / steps
    local b = ball(math.min(a, 1.5708))
    add(ax, b[2] + dy, b[3] + dz, b)
  end
  return w
end
