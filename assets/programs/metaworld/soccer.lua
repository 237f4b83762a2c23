-- Reference program for metaworld/soccer (plays the LLM's part offline).
-- The hand cannot follow the ball into the goal (the wrist meets the goal's roof 0.1 m in front
-- of goal), so the ball is rolled in: take it between the pads, carry it 2 cm above the table to
-- in line with the goal, DROP_Y in front of it, and let it drop from SET_Z above the table; rise
-- just clear of it, close the claws behind it and push it along +y at full speed (1 cm per
-- step), stopping 0.11 m in front of the goal: the ball rolls on into the goal.
-- The ball rolls freely, so where it lies when let go decides the shot, and the program cannot
-- see it again: pressed onto the table while held, the ball turns between the pads (about their
-- axis, which nothing resists) and rolls off along x once free (36-90 % of 50 episodes when let
-- go on the table); dropped from 1.2 cm it lies still enough (seed 0, with a slower retreat than
-- this program's: 0.6 cm 86 %, 1.2 cm 96 %, 1.6 cm 94 %, 2 cm 92 %). Let go 0.12-0.125 m from the
-- goal instead of 0.13, nearly every episode failed (not looked into).
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
local DROP_Y = 0.13
local SET_Z = 0.012
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local bx, by, bz = init_obj[1], init_obj[2], init_obj[3]
  local gx, gy = goal[1], goal[2]
  local grip_z = math.max(0.025, bz + 0.004)   -- pads around the ball's middle
  local drop_y = gy - DROP_Y
  local push_z = bz + 0.004                     -- the closed claws behind the ball's centre
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z, grip, obj) w[#w + 1] = { { x, y, z }, obj, g, grip } end
  local ball = { bx, by, bz }
  local put = { gx, drop_y, bz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, ball)
  add(bx, by, bz + 0.10, 0.0, ball)
  add(bx, by, grip_z, 0.0, ball)
  for _ = 1, 3 do add(bx, by, grip_z, 1.0, ball) end      -- close, let the grip settle
  add(bx, by, grip_z + 0.01, 1.0, { bx, by, bz + 0.01 })
  add(bx, by, grip_z + 0.02, 1.0, { bx, by, bz + 0.02 })
  add(gx, drop_y, grip_z + 0.02, 1.0, { gx, drop_y, bz + 0.02 })
  for _ = 1, 4 do add(gx, drop_y, SET_Z + bz, 1.0, put) end
  for _ = 1, 2 do add(gx, drop_y, SET_Z + bz, 0.0, put) end   -- let go
  add(gx, drop_y, bz + 0.06, 0.0, put)                    -- rise out of the ball's way
  add(gx, drop_y - 0.045, bz + 0.06, 1.0, put)             -- close the claws behind it
  add(gx, drop_y - 0.05, push_z, 1.0, put)
  add(gx, gy - 0.11, push_z, 1.0, { gx, gy, bz })          -- push: the ball rolls on
  for _ = 1, 30 do add(gx, gy - 0.11, push_z, 1.0, { gx, gy, bz }) end
  return w
end
