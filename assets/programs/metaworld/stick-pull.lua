-- Reference program for metaworld/stick-pull (plays the LLM's part offline).
-- Grip the stick across its width 0.01 m behind its centre and wait for the grip, lift it
-- (easing in) to the height of the loop's middle, line it up with the loop behind it, slide it in
-- along +x until its end is 1.5 cm past the loop's middle (the palm stays 1 cm behind the
-- loop), lay it on the loop's lower bar pressing 2 mm, so that friction holds the thermos to the
-- stick, and drag the thermos at 3 mm per step, slowing down at the end, until the loop's middle
-- is over the goal. The loop's middle starts at (0.2, 0.6, 0.132) and its lower bar's top is at
-- z 0.074 (from the task text).
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 4 cm stick at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local back = 0.01                           -- ee behind the stick's centre
  local sx, sy, sz = init_obj[1] - back, init_obj[2], init_obj[3]
  local grip_dz = 0.01                        -- ee above the stick's centre
  local reach = 0.05 + back                   -- the stick's +x end ahead of ee
  local lx, ly, lz = 0.2, 0.6, 0.132          -- the loop's middle
  local bar_top = 0.074
  local press = 0.002
  local drag_z = bar_top + 0.02 + grip_dz - press
  local step = 0.003                          -- drag speed, m per step
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x + back, y, z - grip_dz }, g, grip }
  end
  local obj0 = { init_obj[1], sy, sz }
  local grasp_z = math.max(0.025, sz + grip_dz)
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, obj0)
  add(sx, sy, grasp_z + 0.08, 0.0, obj0)
  add(sx, sy, grasp_z, 0.0, obj0)
  for _ = 1, 3 do add(sx, sy, grasp_z, 1.0, obj0) end    -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do   -- ease into the lift
    z = z + dz
    add(sx, sy, z, 1.0)
  end
  local in_z = lz + grip_dz                   -- the stick's centre at the loop's middle
  add(sx, sy, in_z, 1.0)
  local out_x = lx - 0.04 - reach             -- the stick's end 4 cm short of the loop
  add(out_x, ly, in_z, 1.0)
  local in_x = lx + 0.015 - reach             -- its end 1.5 cm through
  local n = math.ceil((in_x - out_x) / 0.005)
  for i = 1, n do add(out_x + (in_x - out_x) * i / n, ly, in_z, 1.0) end
  add(in_x, ly, drag_z + press, 1.0)          -- onto the lower bar
  add(in_x, ly, drag_z, 1.0)
  -- Drag along the straight line that brings the loop's middle over the goal.
  local dx, dy = goal[1] - lx, goal[2] - ly
  local dist = math.sqrt(dx * dx + dy * dy)
  local ramp = { 0.8, 0.6, 0.45, 0.3, 0.2, 0.12, 0.06 }   -- fractions of the speed, at the end
  local ramp_len = 0
  for _, f in ipairs(ramp) do ramp_len = ramp_len + f * step end
  local along = {}
  local s = 0
  while s + step < dist - ramp_len do
    s = s + step
    along[#along + 1] = s
  end
  for _, f in ipairs(ramp) do
    s = math.min(dist, s + f * step)
    along[#along + 1] = s
  end
  along[#along + 1] = dist
  for _, d in ipairs(along) do add(in_x + dx * d / dist, ly + dy * d / dist, drag_z, 1.0) end
  for _ = 1, 3 do add(in_x + dx, ly + dy, drag_z, 1.0) end
  return w
end
