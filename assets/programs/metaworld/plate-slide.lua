-- Reference program for metaworld/plate-slide (plays the LLM's part offline).
-- Close the claws and work low over the table: push the plate sideways by its x face, at 3 mm per
-- step (a plate pushed faster coasts on: 50 g against a damping of 1 N s/m), until it is lined up
-- with the goal, go round its corner to behind its -y face, and push it straight into the net
-- until its centre is 2 cm short of the goal.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ox, oy, oz = init_obj[1], init_obj[2], init_obj[3]
  local gx, gy = goal[1], goal[2]
  local z = 0.025                     -- the claws' bottom 1 cm above the table
  local back = 0.07                   -- plate half size 0.05, claws' half depth 0.015, 5 mm
  local side = 0.065                  -- plate half size 0.05, claws' half width 0.01, 5 mm
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, zz, obj) w[#w + 1] = { { x, y, zz }, obj, g, 1.0 } end
  local plate = { ox, oy, oz }
  add(init_ee[1], init_ee[2], init_ee[3], plate)
  if math.abs(gx - ox) > 0.01 then
    local s = gx > ox and 1 or -1     -- push from the side away from the goal
    add(ox - s * side, oy, 0.1, plate)
    add(ox - s * side, oy, z, plate)
    local stop = gx - s * (side - 0.005 + 0.012)  -- it coasts about 12 mm after 3 mm steps
    local x = ox - s * side
    while (stop - x) * s > 0 do
      x = x + s * math.min(0.003, (stop - x) * s)
      plate = { x + s * (side - 0.005), oy, oz }
      add(x, oy, z, plate)
    end
    plate = { gx, oy, oz }
    add(gx - s * side, oy - back, z, plate)
  else
    add(ox, oy - back, 0.1, plate)
  end
  add(gx, oy - back, z, plate)
  add(gx, gy - 0.02 - back + 0.005, z, { gx, gy - 0.02, oz })
  return w
end
