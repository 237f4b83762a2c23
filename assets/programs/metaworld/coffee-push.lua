-- Reference program for metaworld/coffee-push (plays the LLM's part offline).
-- Open the claws around the cup's middle, close them, lift the mug 4 mm and carry it to 0.015 m
-- short of the spot under the spout, where the palm (0.065 m ahead of ee) stays clear of the
-- spout; obj is then 0.04 m from the goal.
-- obj is the mug's centre of mass, (0.0031, 0, 0.0356) from the middle of its bottom (the
-- detailed task text).
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local mx, my = init_obj[1] - 0.0031, init_obj[2]       -- the mug's origin
  local com = { 0.0031, 0.0, 0.0356 }
  local grip_z, lift = 0.04, 0.004
  local gy = my
  local ex, ey = goal[1], goal[2] - 0.015             -- where the mug's origin is carried
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj) w[#w + 1] = { { x, y, z }, obj, g, grip } end
  local function mug(x, y, z) return { x + com[1], y + com[2], z + com[3] } end
  local m0 = { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, m0)
  add(mx, gy, 0.15, 0.0, m0)
  add(mx, gy, grip_z, 0.0, m0)
  for _ = 1, 3 do add(mx, gy, grip_z, 1.0, m0) end        -- close, let the grip settle
  add(mx, gy, grip_z + lift, 1.0, mug(mx, gy, lift))
  add(ex, ey, grip_z + lift, 1.0, mug(ex, ey, lift))
  for _ = 1, 3 do add(ex, ey, grip_z + lift, 1.0, mug(ex, ey, lift)) end
  return w
end
