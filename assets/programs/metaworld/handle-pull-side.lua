-- Reference program for metaworld/handle-pull-side (plays the LLM's part offline).
-- With the claws open, come down around the lever at obj (its 0.064 m width lies along y, the
-- way the claws close), ee at obj; close on it, wait for the pads to squeeze, then lift at 5 mm
-- per step until ee is 0.032 m below the goal's height, near the top of the handle's travel.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local ox, oy, oz = init_obj[1], init_obj[2], init_obj[3]
  local top = goal[3] - 0.032
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(z, closure, lifted) w[#w + 1] = { { ox, oy, z }, { ox, oy, oz + lifted }, g, closure } end
  w[1] = { { init_ee[1], init_ee[2], init_ee[3] }, { ox, oy, oz }, g, 0.0 }
  add(oz + 0.08, 0.0, 0)
  add(oz, 0.0, 0)
  for _ = 1, 3 do add(oz, 1.0, 0) end
  local z = oz
  while z < top do
    z = math.min(z + 0.005, top)
    add(z, 1.0, z - oz)
  end
  return w
end
