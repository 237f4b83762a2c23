-- Reference program for metaworld/stick-push (plays the LLM's part offline).
-- Grip the stick across its width 5 mm ahead of its centre (Meta-World's reward wants the tcp
-- near a point 0.015 m ahead of it) and wait for the grip, lift it (easing in) to the height of
-- the thermos's body, bring its +x end to 2 cm behind the thermos at the thermos's y (its axis
-- starts at (0.2, 0.6), from the task text), and push along +x until the thermos's axis is level
-- with the goal.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes, from the grasp on; the pads stop on the 4 cm stick at about 0.5.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ahead = 0.005                         -- ee ahead of the stick's centre
  local sx, sy, sz = init_obj[1] + ahead, init_obj[2], init_obj[3]
  local grip_dz = 0.01                        -- ee above the stick's centre
  local reach = 0.05 - ahead                  -- the stick's +x end ahead of ee
  local thermos_x, thermos_y, thermos_r = 0.2, 0.6, 0.06
  local push_z = 0.1                          -- ee; the stick's centre 0.09 m up
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x - ahead, y, z - grip_dz }, g, grip }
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
  add(sx, sy, push_z, 1.0)
  local start_x = thermos_x - thermos_r - reach - 0.02
  add(start_x, thermos_y, push_z, 1.0)
  local stop_x = goal[1] - thermos_r - reach       -- the thermos's axis at the goal's x
  local n = math.ceil((stop_x - start_x) / 0.01)
  for i = 1, n do add(start_x + (stop_x - start_x) * i / n, thermos_y, push_z, 1.0) end
  for _ = 1, 3 do add(stop_x, thermos_y, push_z, 1.0) end
  return w
end
