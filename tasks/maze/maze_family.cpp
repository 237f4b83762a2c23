// The maze family plugin (docs/maze.md): grid mazes for a point agent. Each task is a layout; a
// "-dynamic" task is its base layout with a blocker that appears on the reference path while the
// episode runs (docs/dynamic.md), served its base task's program by world_model/reference.
#include "maze_task.hpp"

#include <lwm/error.hpp>
#include <lwm/plugin.hpp>

namespace lwm::maze {

namespace {

// The paper's maze (Fig. 1a): start (1, 1), goal (1, 8), obstacle cells (1, 2) and (2, 2) right
// in front of the start, so the straight way up is shut.
MazeLayout paper() {
  MazeLayout m;
  m.name = "paper";
  m.rows = {".....", ".....", ".##..", ".....", ".....", ".....", ".....", ".....", ".....", "....."};
  m.starts = {{1, 1}};
  m.goals = {{1, 8}};
  m.horizon = 300;
  m.description =
      "Maze: move the agent from its start cell (1, 1) to the goal cell (1, 8) of a 5 x 10 grid, through free "
      "cells only; the obstacle cells (1, 2) and (2, 2) stand between them.";
  m.description_detailed = "Obstacle cells: (1, 2) and (2, 2).";
  return m;
}

// A larger maze with corridors one cell wide; start and goal are drawn per episode from the
// bottom-left and top-right corners.
MazeLayout large() {
  MazeLayout m;
  m.name = "large";
  m.rows = {
      "............",  // y 0
      ".##.####.##.",  // y 1
      ".#......#...",  // y 2
      ".#.####.#.#.",  // y 3
      "...#....#.#.",  // y 4
      "##.#.####.#.",  // y 5
      "...#......#.",  // y 6
      ".####.###.#.",  // y 7
      "......#...#.",  // y 8
      ".####.#.###.",  // y 9
      ".#....#.....",  // y 10
      "...##...##..",  // y 11
  };
  m.starts = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {3, 1}, {0, 2}, {2, 2}};
  m.goals = {{9, 10}, {10, 10}, {11, 10}, {10, 11}, {11, 11}, {11, 9}};
  m.horizon = 1000;
  m.description =
      "Large maze: move the agent from its start cell near the bottom-left corner to the goal cell near the "
      "top-right corner of a 12 x 12 grid, through free cells only (the map is in the detailed description).";
  m.description_detailed = "Obstacle cells are the '#' of the map.";
  return m;
}

MazeLayout dynamic(MazeLayout m) {
  m.name += "-dynamic";
  m.dynamic = true;
  return m;
}

using Layout = MazeLayout (*)();
const std::pair<const char*, Layout> kTasks[] = {
    {"paper", &paper},
    {"large", &large},
    {"paper-dynamic", [] { return dynamic(paper()); }},
    {"large-dynamic", [] { return dynamic(large()); }},
};

class MazeFamily final : public TaskFamily {
 public:
  MazeFamily(const Params&, const HostContext&) {}

  std::vector<std::string> task_names() const override {
    std::vector<std::string> names;
    for (const auto& [name, make] : kTasks) names.emplace_back(name);
    return names;
  }

  std::unique_ptr<Task> make_task(const std::string& name) const override {
    for (const auto& [known, make] : kTasks)
      if (name == known) return std::make_unique<MazeTask>(make());
    throw unknown_task_error("maze", name, task_names());
  }
};

}  // namespace

}  // namespace lwm::maze

LWM_PLUGIN(lwm::maze::MazeFamily, "family", "maze", "0.1.0",
           "Grid mazes for a point agent (the paper's Fig. 1a) in a Bullet world: one-axis moves of at most one "
           "cell per step, obstacle cells as static boxes");
