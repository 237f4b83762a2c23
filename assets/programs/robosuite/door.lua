-- Reference program for robosuite/door (plays the LLM's part offline).
-- The handle's bar lies on the line from the hinge (goal) through obj; the panel is 0.1 m behind
-- that line, away from the robot. Close the fingers, rise, come down on the bar's free end and
-- push it 0.045 m down (the lever turns about 0.5 rad and the latch lets go), rise up and over (not back along the way down, which a policy of the state could not tell from it), go
-- down into the gap between the bar and the panel (0.033 m behind the bar, so that the 0.2 m long
-- palm, which passes over the bar, stays off the panel), and carry that point along its circle about
-- the hinge through 0.45 rad: the fingers drag the bar and the door swings open (to its 0.4 rad stop).
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local hx, hy, hz = init_obj[1], init_obj[2], init_obj[3]
  local gx, gy = goal[1], goal[2]
  local dx, dy = hx - gx, hy - gy
  local len = math.sqrt(dx * dx + dy * dy)
  local ux, uy = dx / len, dy / len              -- along the bar, from the hinge to the handle
  local nx, ny = uy, -ux                           -- towards the panel: away from the robot (+x)
  if nx < 0 then nx, ny = -nx, -ny end
  local turn = (uy > 0) and 1 or -1                -- the sense that swings the handle towards -x
  local over_z = hz + 0.10
  local press_x, press_y = hx - 0.035 * ux, hy - 0.035 * uy   -- near the bar's free end
  local gap_x, gap_y = hx + 0.033 * nx, hy + 0.033 * ny   -- in the gap, near the bar: the palm clears the panel
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local h0 = { hx, hy, hz }
  local function add(x, y, z, obj) w[#w + 1] = { { x, y, z }, obj or h0, g, 1.0 } end
  add(init_ee[1], init_ee[2], init_ee[3])
  add(init_ee[1], init_ee[2], over_z)
  add(press_x, press_y, over_z)
  add(press_x, press_y, hz + 0.03)
  for _, dz in ipairs({ 0.0, -0.01, -0.02, -0.023, -0.023 }) do add(press_x, press_y, hz + dz) end
  -- rise on another path than the descent (up and over towards the gap), so that no state of
  -- the way down is passed again on the way up
  add(press_x + 0.5 * (gap_x - press_x), press_y + 0.5 * (gap_y - press_y), hz + 0.03)
  add(gap_x, gap_y, over_z)
  add(gap_x, gap_y, hz)
  local rx, ry = gap_x - gx, gap_y - gy
  local steps = 14
  for i = 1, steps do
    local a = turn * 0.45 * i / steps
    local c, s = math.cos(a), math.sin(a)
    local ox, oy = dx * c - dy * s, dx * s + dy * c
    add(gx + rx * c - ry * s, gy + rx * s + ry * c, hz, { gx + ox, gy + oy, hz })
  end
  return w
end
