// The maze family (docs/maze.md): moves go along one axis by at most one cell, obstacle cells and
// walls stop the agent, the reference path is the layout's shortest path, and the dynamic
// variants' blocker appears on that path ahead of the agent.
#include <lwm/physics.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/planning.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/plugins.hpp"

namespace {

using lwm::Vec3;

constexpr double kCell = 0.1;


std::unique_ptr<lwm::Task> make(const std::string& name) { return lwm_test::make_task("maze/" + name); }

Eigen::VectorXd act(double x, double y) {
  Eigen::VectorXd a(2);
  a << x, y;
  return a;
}

// Whether a position lies in an obstacle cell: the physics scene has a body "cell_<i>_<j>" for each.
bool in_obstacle_cell(const lwm::Task& task, const Vec3& p) {
  const int i = static_cast<int>(std::floor(p.x() / kCell + 0.5)), j = static_cast<int>(std::floor(p.y() / kCell + 0.5));
  return task.physics()->body_id("cell_" + std::to_string(i) + "_" + std::to_string(j)) >= 0;
}

}  // namespace

TEST(Maze, AFullActionMovesOneCellAlongOneAxis) {
  auto task = make("paper");
  task->reset(3);
  const Vec3 start = task->state().ee;
  ASSERT_LT((start - Vec3(0.1, 0.1, start.z())).norm(), 0.03) << "starts in cell (1, 1)";
  task->step(act(1, 0));  // into (2, 1), free
  Vec3 p = task->state().ee;
  EXPECT_NEAR(p.x() - start.x(), kCell, 1e-12);
  EXPECT_EQ(p.y(), start.y());
  // Both channels set: only the larger one's axis moves, by its share of a cell.
  task->step(act(-0.6, 0.5));
  const Vec3 q = task->state().ee;
  EXPECT_NEAR(q.x() - p.x(), -0.06, 1e-12);
  EXPECT_EQ(q.y(), p.y());
  // The action model predicts the one-axis moves exactly.
  const Vec3 predicted = task->action_model().predict_tcp(act(0, -0.3));
  task->step(act(0, -0.3));
  EXPECT_LT((task->state().ee - predicted).norm(), 1e-12);
}

TEST(Maze, ObstacleCellsAndWallsStopTheAgent) {
  auto task = make("paper");
  task->reset(3);
  const Vec3 start = task->state().ee;
  // (1, 2) is an obstacle cell right above the start: the agent stops at its face.
  for (int k = 0; k < 3; ++k) task->step(act(0, 1));
  const Vec3 p = task->state().ee;
  EXPECT_EQ(p.x(), start.x());
  EXPECT_NEAR(p.y(), 1.5 * kCell - 0.02, 1e-9) << "touching the cell's lower face with its radius";
  EXPECT_FALSE(in_obstacle_cell(*task, p));
  // The west wall: x never goes below the grid's edge minus nothing.
  for (int k = 0; k < 4; ++k) task->step(act(-1, 0));
  EXPECT_NEAR(task->state().ee.x(), -0.5 * kCell + 0.02, 1e-9);
}

TEST(Maze, RandomActionsNeverEnterObstacleCellsOrLeaveTheGrid) {
  for (const char* name : {"paper", "large"}) {
    SCOPED_TRACE(name);
    auto task = make(name);
    const lwm::Box& w = task->spec().workspace;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::uint64_t ep = 0; ep < 3; ++ep) {
      task->reset(ep);
      for (int t = 0; t < 400; ++t) {
        const Vec3 before = task->state().ee;
        task->step(act(u(rng), u(rng)));
        const Vec3 p = task->state().ee;
        ASSERT_FALSE(in_obstacle_cell(*task, p)) << "step " << t;
        ASSERT_TRUE(w.contains(p, 1e-9)) << "step " << t;
        ASSERT_LE((p - before).cwiseAbs().maxCoeff(), kCell + 1e-12);
        ASSERT_TRUE(p.x() == before.x() || p.y() == before.y()) << "one axis per step";
      }
    }
  }
}

TEST(Maze, SuccessIsTheAgentInTheGoalCell) {
  auto task = make("paper");
  task->reset(0);
  const Vec3 goal = task->state().goal;
  EXPECT_NEAR(goal.x(), 0.1, 1e-12);
  EXPECT_NEAR(goal.y(), 0.8, 1e-12);
  // Around the obstacles by hand: west, north seven cells, east.
  bool success = false;
  std::vector<Eigen::VectorXd> moves = {act(-1, 0)};
  for (int k = 0; k < 7; ++k) moves.push_back(act(0, 1));
  moves.push_back(act(1, 0));
  for (std::size_t k = 0; k < moves.size(); ++k) {
    lwm::StepResult r = task->step(moves[k]);
    EXPECT_EQ(r.success, k + 1 == moves.size()) << "move " << k;
    success = r.success;
  }
  EXPECT_TRUE(success);
}

TEST(Maze, TheBlockerAppearsOnTheShortestPathAheadAndTheSweepSeesIt) {
  for (const char* name : {"paper-dynamic", "large-dynamic"}) {
    SCOPED_TRACE(name);
    auto task = make(name);
    const int blocker = task->physics()->body_id("blocker");
    ASSERT_GE(blocker, 0);
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      const Eigen::VectorXd first = task->reset(seed);
      ASSERT_EQ(first.size(), 11) << "a dynamic maze observes its blocker";
      EXPECT_EQ(first[10], 0.0) << "not there yet";
      const Vec3 parked = task->physics()->body_pose(blocker).pos;
      lwm::GripperScene scene(*task);
      bool appeared = false;
      Eigen::VectorXd obs;
      // Waiting in place: the blocker's time comes anyway, on the path ahead of the start cell.
      for (int t = 0; t < 60 && !appeared; ++t) {
        const lwm::StepResult r = task->step(act(0, 0));
        appeared = r.info.at("obstacle") > 0;
        obs = r.obs;
      }
      ASSERT_TRUE(appeared) << "seed " << seed << ": the blocker appears within the first steps";
      const Vec3 at = task->physics()->body_pose(blocker).pos;
      EXPECT_EQ(obs[10], 1.0);
      EXPECT_EQ(obs[8], at.x()) << "the observation holds where it appeared";
      EXPECT_EQ(obs[9], at.y());
      EXPECT_GT((at - parked).norm(), 0.5);
      EXPECT_FALSE(in_obstacle_cell(*task, at)) << "on a free cell";
      const Vec3 agent = task->state().ee;
      // Two or three cells along a shortest path: as many cells away (|dx| + |dy|), up to the jitter.
      EXPECT_GE((at - agent).head<2>().lpNorm<1>(), 2 * kCell - 0.045) << "at least two cells ahead";
      EXPECT_LE((at - agent).head<2>().lpNorm<1>(), 3 * kCell + 0.045);
      // The FCL mirror sees it: the agent is free where it is, and would hit the blocker in its cell.
      scene.update(*task);
      EXPECT_FALSE(scene.collides(agent));
      bool hits_blocker = false;
      for (const auto& c : scene.contacts(Vec3(at.x(), at.y(), agent.z()))) hits_blocker |= c.body_b == "blocker";
      EXPECT_TRUE(hits_blocker);
    }
  }
}

TEST(Maze, SameSeedSameBlocker) {
  auto a = make("large-dynamic"), b = make("large-dynamic");
  a->reset(9);
  b->reset(9);
  for (int t = 0; t < 30; ++t) {
    a->step(act(0, 0));
    b->step(act(0, 0));
  }
  const int id = a->physics()->body_id("blocker");
  EXPECT_EQ(a->physics()->body_pose(id).pos, b->physics()->body_pose(id).pos);
}
