#pragma once
// A grid maze seen from above (the paper's Fig. 1a), docs/maze.md. A point agent (a sphere in a
// Bullet world) moves in the plane z = kAgentZ among obstacle cells and border walls, which are
// static boxes of the same world, so feedback/fcl sweeps it and replan/ompl plans for it like a
// gripper. Each step moves the agent along one axis only (the action's larger channel), by at
// most one cell, and no further than the first box in the way.
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace lwm::maze {

/// A cell by its grid indices: centre at (i, j) * kCell.
struct Cell {
  int i = 0, j = 0;
  bool operator==(const Cell& o) const { return i == o.i && j == o.j; }
};

/// The maze: rows[j][i] is '#' for an obstacle cell, '.' for a free one (row j = y index j).
/// Start and goal cells are drawn per episode from the free cells of their regions.
struct MazeLayout {
  std::string name;
  std::vector<std::string> rows;
  std::vector<Cell> starts, goals;  ///< candidate cells (free)
  int horizon = 200;
  bool dynamic = false;  ///< a blocker appears on the reference path (docs/dynamic.md)
  std::string description, description_detailed;  ///< task texts (the family adds the grid's)
};

class MazeTask final : public Task {
 public:
  static constexpr double kCell = 0.1;        ///< m, cell side
  static constexpr double kAgentRadius = 0.02;
  static constexpr double kAgentZ = 0.05;     ///< the plane the agent moves in
  static constexpr double kWallHeight = 0.1;  ///< boxes span z [0, kWallHeight]
  static constexpr double kJitter = 0.02;     ///< m: the start is drawn this far around its cell's centre

  explicit MazeTask(MazeLayout layout);
  ~MazeTask() override;

  const TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t seed) override;
  StepResult step(const Action& a) override;
  State state() const override;
  const ActionModel& action_model() const override;
  const PhysicsWorld* physics() const override { return world_.get(); }

  int nx() const { return static_cast<int>(layout_.rows.front().size()); }
  int ny() const { return static_cast<int>(layout_.rows.size()); }
  bool free(const Cell& c) const;  ///< inside the grid and not an obstacle cell of the layout
  Cell cell_of(const Vec3& p) const;
  Vec3 centre(const Cell& c) const;
  /// Breadth-first shortest path of cells from `from` to `to` over the layout (neighbours in the
  /// order +x, -x, +y, -y, first discovery wins), as the reference programs compute it; empty
  /// when there is none.
  std::vector<Cell> shortest_path(const Cell& from, const Cell& to) const;
  /// How far (m, signed, along `axis` 0 = x or 1 = y) the agent at `p` can move by up to `d`
  /// before it touches a box of the world at the boxes' current poses.
  double free_travel(const Vec3& p, int axis, double d) const;

 private:
  Eigen::VectorXd observation() const;
  void place_blocker();

  MazeLayout layout_;
  TaskSpec spec_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<ActionModel> model_;
  int agent_ = -1, blocker_ = -1;
  std::vector<int> boxes_;  ///< bodies that block the agent
  Vec3 pos_ = Vec3::Zero(), goal_ = Vec3::Zero();
  int steps_ = 0;
  // Dynamic variant: the reference path of this episode and when and where the blocker appears.
  std::vector<Cell> path_;
  int blocker_step_ = -1, blocker_ahead_ = 2;
  bool blocker_placed_ = false;
};

}  // namespace lwm::maze
