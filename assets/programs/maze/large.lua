-- Reference program for maze/large (plays the LLM's part offline).
-- Breadth-first search over the map from the agent's cell to the goal cell, then one waypoint per
-- cell centre: every move is one cell along x or y.
-- Each waypoint is { {ee x, y, z}, {object x, y, z}, {goal x, y, z}, gripper closure 0..1 }.
local CELL = 0.1
local MAP = {                      -- MAP[j + 1]:sub(i + 1, i + 1) is cell (i, j); '#' blocks
  "............", ".##.####.##.", ".#......#...", ".#.####.#.#.", "...#....#.#.", "##.#.####.#.",
  "...#......#.", ".####.###.#.", "......#...#.", ".####.#.###.", ".#....#.....", "...##...##..",
}

function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local nx, ny, z = #MAP[1], #MAP, init_ee[3]
  local function cell(v) return math.floor(v / CELL + 0.5) end
  local function free(i, j)
    return i >= 0 and j >= 0 and i < nx and j < ny and MAP[j + 1]:sub(i + 1, i + 1) ~= "#"
  end
  local function key(i, j) return j * nx + i end
  local si, sj, gi, gj = cell(init_ee[1]), cell(init_ee[2]), cell(goal[1]), cell(goal[2])
  local parent = { [key(si, sj)] = -1 }
  local queue, head = { { si, sj } }, 1
  local moves = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } }
  while head <= #queue do
    local c = queue[head]
    head = head + 1
    if c[1] == gi and c[2] == gj then break end
    for _, m in ipairs(moves) do
      local i, j = c[1] + m[1], c[2] + m[2]
      if free(i, j) and parent[key(i, j)] == nil then
        parent[key(i, j)] = key(c[1], c[2])
        queue[#queue + 1] = { i, j }
      end
    end
  end
  assert(parent[key(gi, gj)] ~= nil, "the goal cell cannot be reached")
  local cells = {}
  local k = key(gi, gj)
  while k ~= -1 do
    table.insert(cells, 1, k)
    k = parent[k]
  end
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y)
    w[#w + 1] = { { x, y, z }, { x, y, z }, g, 0.0 }
  end
  add(init_ee[1], init_ee[2])
  for _, c in ipairs(cells) do add((c % nx) * CELL, (c // nx) * CELL) end
  return w
end
