-- Reference program for tabletop/cube-on-pedestal (plays the LLM's part offline; served by
-- world_model/reference with programs=<this example>/programs).
-- Hover over the cube, descend with the gripper open, close and let the grip settle, lift
-- (easing in), carry it high over the pedestal, lower it onto the pedestal's top (the goal is
-- where the cube's centre rests there), open the gripper and rise clear.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
-- Closure 1 squeezes; the pads stop on the 4 cm cube at about 0.5, so the carry asks for 0.6.
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local cx, cy, cz = init_obj[1], init_obj[2], init_obj[3]
  local grasp_z = math.max(0.025, cz + 0.005)   -- pads around the cube's middle
  local carry_z = goal[3] + 0.08                 -- the cube's bottom well above the pedestal
  local place_z = goal[3] + 0.005
  local g = { goal[1], goal[2], goal[3] }
  local hold = 0.6
  local w = {}
  local function add(x, y, z, grip, obj)
    w[#w + 1] = { { x, y, z }, obj or { x, y, z - 0.005 }, g, grip }
  end
  local at_rest = { cx, cy, cz }
  add(init_ee[1], init_ee[2], init_ee[3], 0.0, at_rest)
  add(cx, cy, cz + 0.10, 0.0, at_rest)
  add(cx, cy, grasp_z, 0.0, at_rest)
  for _ = 1, 3 do add(cx, cy, grasp_z, 1.0, at_rest) end   -- close, let the grip settle
  local z = grasp_z
  for _, dz in ipairs({ 0.002, 0.004, 0.006, 0.008 }) do    -- ease into the lift
    z = z + dz
    add(cx, cy, z, hold)
  end
  add(cx, cy, carry_z, hold)
  add(goal[1], goal[2], carry_z, hold)
  add(goal[1], goal[2], place_z + 0.03, hold)
  add(goal[1], goal[2], place_z, hold)
  local placed = { goal[1], goal[2], goal[3] }
  for _ = 1, 3 do add(goal[1], goal[2], place_z, 0.0, placed) end   -- let go
  add(goal[1], goal[2], carry_z, 0.0, placed)                       -- and rise clear
  return w
end
