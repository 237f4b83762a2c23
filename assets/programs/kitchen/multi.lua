-- Reference program for kitchen/multi (plays the LLM's part offline).
-- Works the elements one after the other, in the order of the fifth argument `elements` (each
-- { name = ..., obj = {x, y, z}, goal = {x, y, z} }): for each, the motion of its single-element
-- program (assets/programs/kitchen/<name>.lua), then the fingertips rise clear of it and travel
-- high to above where the next one starts. The microwave's pin is grasped with open fingers and
-- let go before rising; every other element is pushed with the fingers closed.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
local travel_z = 2.02                 -- above the microwave (1.9) and the cabinets' tops (1.95)

local w, g, obj = {}, nil, nil
local function add(x, y, z, grip, o) w[#w + 1] = { { x, y, z }, o or obj, g, grip } end
local function last() return w[#w][1], w[#w][4] end

-- Leaves the element just worked: straight up to the travel height with the same closure.
local function rise()
  local p, grip = last()
  add(p[1], p[2], travel_z, grip)
end

-- Goes to above (x, y) at the travel height, then down to z + above, with closure grip.
local function approach(x, y, z, above, grip)
  local p = last()
  if p[3] < travel_z - 1e-9 then add(p[1], p[2], travel_z, grip) end
  add(x, y, travel_z, grip)
  add(x, y, z + above, grip)
end

-- Comes down at at(0), then drives the closed fingertips along at(a) for a in (0, turn] in
-- `steps` waypoints at height z, the object point following (at's last two values, height oz);
-- then rises.
local function sweep(at, z, above, turn, steps, oz)
  local x0, y0 = at(0)
  approach(x0, y0, z, above, 1.0)
  add(x0, y0, z, 1.0)
  for i = 1, steps do
    local x, y, px, py = at(turn * i / steps)
    add(x, y, z, 1.0, { px, py, oz })
  end
  rise()
end

local phases = {}

function phases.microwave(e)
  local cx, cy = -0.7738, 0.338
  local o = e.obj
  local r = math.sqrt((o[1] - cx) ^ 2 + (o[2] - cy) ^ 2)
  local phi0 = math.atan(o[2] - cy, o[1] - cx)
  local z = o[3] + 0.005
  local turn, steps = -0.9, 18
  approach(o[1], o[2], z, 0.08, 0.0)
  add(o[1], o[2], z, 0.0)
  for _ = 1, 3 do add(o[1], o[2], z, 1.0) end       -- close on the pin
  local x, y
  for i = 1, steps do
    local phi = phi0 + turn * i / steps
    x, y = cx + r * math.cos(phi), cy + r * math.sin(phi)
    add(x, y, z, 1.0, { x, y, o[3] })
  end
  for _ = 1, 2 do add(x, y, z, 0.0) end             -- let go of the pin
  rise()
end

function phases.kettle(e)
  local o = e.obj
  local dx, dy = e.goal[1] - o[1], e.goal[2] - o[2]
  local n = math.sqrt(dx * dx + dy * dy)
  dx, dy = dx / n, dy / n
  local back, push, far = 0.086, 0.32, 0.12
  local z = o[3] + 0.029
  local sx, sy = o[1] - back * dx, o[2] - back * dy
  approach(sx - far * dx, sy - far * dy, z, 0.15, 1.0)
  add(sx - far * dx, sy - far * dy, z, 1.0)
  add(sx, sy, z, 1.0)
  add(sx + push * dx, sy + push * dy, z, 1.0, { o[1] + push * dx, o[2] + push * dy, o[3] })
  -- back off from the pot before rising: the hand leans over it
  add(sx + (push - 0.05) * dx, sy + (push - 0.05) * dy, z, 1.0)
  rise()
end

local function knob(e)
  local o = e.obj
  local ax, ay = o[1] + 0.04, o[2]
  local z = o[3] + 0.005
  local rx, ry = -0.035, -0.024
  local turn, steps = -1.05, 12
  local function at(a)
    local c, s = math.cos(a), math.sin(a)
    return ax + rx * c - ry * s, ay + rx * s + ry * c, ax - 0.04 * c, ay - 0.04 * s
  end
  sweep(at, z, 0.1, turn, steps, o[3])
end
phases["bottom-burner"] = knob
phases["top-burner"] = knob

phases["light-switch"] = function(e)
  local o = e.obj
  local fx, fy, fz = o[1], o[2], o[3] - 0.07
  local off, up = -0.025, 0.06
  local turn, steps = -0.75, 10
  local function at(a)
    local c, s = math.cos(a), math.sin(a)
    return fy + off * c - up * s, fz + off * s + up * c, fy - 0.07 * s, fz + 0.07 * c
  end
  local y0, z0 = at(0)
  approach(fx, y0 - 0.05, z0, 0.1, 1.0)
  add(fx, y0 - 0.05, z0, 1.0)
  add(fx, y0, z0, 1.0)
  for i = 1, steps do
    local y, z, ty, tz = at(turn * i / steps)
    add(fx, y, z, 1.0, { fx, ty, tz })
  end
  local p = last()
  add(fx, p[2] - 0.05, p[3], 1.0)                   -- off the lever before rising
  rise()
end

phases["slide-cabinet"] = function(e)
  local o = e.obj
  local side, push = 0.036, 0.32
  approach(o[1] - side, o[2], o[3], 0.1, 1.0)
  add(o[1] - side, o[2], o[3], 1.0)
  add(o[1] - side + push, o[2], o[3], 1.0, { o[1] + push, o[2], o[3] })
  local p = last()
  add(p[1], p[2] - 0.06, p[3], 1.0)                 -- out from under the cabinet before rising
  rise()
end

phases["hinge-cabinet"] = function(e)
  local cx, cy = 0.54, -0.25
  local o = e.obj
  local r = math.sqrt((o[1] - cx) ^ 2 + (o[2] - cy) ^ 2)
  local phi0 = math.atan(o[2] - cy, o[1] - cx)
  local behind = 0.03
  local z = o[3] + 0.005
  local turn, steps = 1.52, 24
  local function at(a)
    local phi = phi0 + a
    local px, py = cx + r * math.cos(phi), cy + r * math.sin(phi)
    return px + behind * math.sin(phi), py - behind * math.cos(phi), px, py
  end
  sweep(at, z, 0.08, turn, steps, o[3])
end

function generate_trajectory(init_obj, goal, init_ee, init_gripper, elements)
  if elements == nil then error("kitchen/multi passes its elements as the fifth argument") end
  w = {}
  g, obj = { goal[1], goal[2], goal[3] }, { init_obj[1], init_obj[2], init_obj[3] }
  add(init_ee[1], init_ee[2], init_ee[3], init_gripper)
  for _, e in ipairs(elements) do
    local phase = phases[e.name]
    if phase == nil then error("no phase for element '" .. tostring(e.name) .. "'") end
    g, obj = { e.goal[1], e.goal[2], e.goal[3] }, { e.obj[1], e.obj[2], e.obj[3] }
    phase(e)
  end
  return w
end
