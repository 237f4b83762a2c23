-- Reference program for metaworld/door-open (plays the LLM's part offline).
-- The hinge is at goal + (0.115, 0.35, 0). Close the claws, rise, go above the gap between the
-- handle bar and the door panel, lower the claws into it (the palm passes over the bar), then
-- carry that point along its circle about the hinge through 1.75 rad: the claws drag the bar and
-- the door swings open towards the robot and to the left.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local hx, hy = goal[1] + 0.115, goal[2] + 0.35   -- hinge
  local hook_x, hook_y = 0.33, -0.10               -- in the closed door's frame, from the hinge
  local handle_x, handle_y = init_obj[1] - hx, init_obj[2] - hy
  local z = init_obj[3] - 0.005
  local over_z = z + 0.15
  local turn, steps = -1.75, 18
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function rotate(x, y, a)
    local c, s = math.cos(a), math.sin(a)
    return x * c - y * s, x * s + y * c
  end
  local function add(x, y, zz, obj) w[#w + 1] = { { x, y, zz }, obj, g, 1.0 } end
  local handle0 = { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], handle0)
  add(init_ee[1], init_ee[2], over_z, handle0)
  add(hx + hook_x, hy + hook_y, over_z, handle0)
  for i = 0, steps do
    local a = turn * i / steps
    local px, py = rotate(hook_x, hook_y, a)
    local ox, oy = rotate(handle_x, handle_y, a)
    add(hx + px, hy + py, z, { hx + ox, hy + oy, init_obj[3] })
  end
  return w
end
