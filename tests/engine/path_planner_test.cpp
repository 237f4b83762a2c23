// The OMPL helper (planning.hpp) in small scenes built here: a wall between start and goal, a
// goal sealed in a box, planner names, PlannerStatus reporting, determinism, detours.
#include <lwm/error.hpp>
#include <lwm/planning.hpp>

#include <gtest/gtest.h>

#include "ompl_status.hpp"
#include "support/error_of.hpp"

using lwm::Vec3;

namespace {

TEST(PathPlanner, StatusesReadAsOmplWritesThem) {
  // result.json's detour notes held PlannerStatus::asString(); PathPlanStatus keeps those texts.
  using S = ompl::base::PlannerStatus;
  for (int i = 0; i < S::TYPE_COUNT; ++i) {
    const S status(static_cast<S::StatusType>(i));
    EXPECT_EQ(to_string(lwm::path_plan_status(status)), status.asString()) << "OMPL status " << i;
  }
}

lwm::Body box_body(const std::string& name, const Vec3& pos, const Vec3& half) {
  lwm::Body b;
  b.name = name;
  b.pose.pos = pos;
  lwm::Shape s;
  s.type = lwm::Shape::Type::box;
  s.size = half;
  s.name = name;
  b.shapes.push_back(s);
  return b;
}

/// A 2 cm ball for a gripper, its centre at the tcp.
std::vector<lwm::Shape> ball() {
  lwm::Shape s;
  s.type = lwm::Shape::Type::sphere;
  s.size = Vec3(0.02, 0, 0);
  s.name = "ball";
  return {s};
}

/// A wall across the whole width of the workspace, 0.2 m high, between x = -0.02 and 0.02: the
/// only way from one side to the other is over it.
lwm::SceneDesc wall_scene() {
  lwm::SceneDesc s;
  s.name = "wall-test";
  s.bodies.push_back(box_body("floor", Vec3(0, 0, -0.01), Vec3(0.5, 0.5, 0.01)));
  s.bodies.push_back(box_body("wall", Vec3(0, 0, 0.1), Vec3(0.02, 0.5, 0.1)));
  return s;
}

const lwm::Box kBounds{Vec3(-0.3, -0.3, 0.0), Vec3(0.3, 0.3, 0.4)};
const Vec3 kStart(-0.15, 0.05, 0.05), kGoal(0.15, -0.05, 0.05);

using lwm_test::error_of;

}  // namespace

TEST(PathPlanner, RRTConnectGoesOverTheWall) {
  lwm::GripperScene scene(wall_scene(), ball(), {});
  ASSERT_TRUE(scene.sweep({kStart, kGoal}, 0.005).hit) << "the straight line must hit the wall";
  EXPECT_EQ(scene.sweep({kStart, kGoal}, 0.005).bodies, std::vector<std::string>{"wall"});
  lwm::PathPlanResult r = lwm::plan_path(scene, kStart, kGoal, kBounds);
  ASSERT_TRUE(r.ok) << r.status << ": " << r.error;
  EXPECT_EQ(r.status, lwm::PathPlanStatus::exact_solution);
  ASSERT_GE(r.path.size(), 3u);
  EXPECT_EQ(r.path.front(), kStart);
  EXPECT_EQ(r.path.back(), kGoal);
  EXPECT_FALSE(scene.sweep(r.path, 0.001).hit) << "the planned path must be collision-free";
  double top = 0;
  for (const Vec3& p : r.path) {
    top = std::max(top, p.z());
    EXPECT_TRUE(kBounds.contains(p, 1e-6));
  }
  EXPECT_GT(top, 0.2 + 0.02) << "over the wall, with the ball's radius";
  EXPECT_GT(r.length, (kGoal - kStart).norm());
}

TEST(PathPlanner, EveryNamedPlannerRunsAndUnknownNamesListTheKnownOnes) {
  lwm::GripperScene scene(wall_scene(), ball(), {});
  lwm::PathPlannerOptions o;
  o.time_limit = 2.0;
  for (const char* name : {"RRT", "KPIECE1", "PRM", "BITstar", "RRTstar"}) {
    o.planner = name;
    o.max_iterations = std::string(name) == "RRTstar" || std::string(name) == "BITstar" ? 3000 : 0;
    lwm::PathPlanResult r = lwm::plan_path(scene, kStart, kGoal, kBounds, o);
    EXPECT_TRUE(r.ok) << name << ": " << r.status << ": " << r.error;
    if (r.ok) {
      EXPECT_FALSE(scene.sweep(r.path, 0.001).hit) << name;
    }
  }
  o.planner = "RRTconect";
  const std::string msg = error_of([&] { lwm::plan_path(scene, kStart, kGoal, kBounds, o); });
  EXPECT_NE(msg.find("unknown OMPL planner 'RRTconect'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'RRTConnect'?"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(known: RRTConnect RRT RRTstar"), std::string::npos) << msg;
  EXPECT_NO_THROW(lwm::check_path_planner("BITstar"));
  EXPECT_EQ(lwm::path_planner_names().front(), "RRTConnect");
}

TEST(PathPlanner, ApproximateSolutionIsAFailureUnlessAllowed) {
  // The goal sits inside a sealed box: no exact path exists, RRT returns its closest approach.
  lwm::SceneDesc s;
  s.name = "sealed";
  const Vec3 c(0.15, 0, 0.15);
  s.bodies.push_back(box_body("lid", c + Vec3(0, 0, 0.06), Vec3(0.07, 0.07, 0.01)));
  s.bodies.push_back(box_body("base", c - Vec3(0, 0, 0.06), Vec3(0.07, 0.07, 0.01)));
  s.bodies.push_back(box_body("side_a", c + Vec3(0.06, 0, 0), Vec3(0.01, 0.07, 0.07)));
  s.bodies.push_back(box_body("side_b", c - Vec3(0.06, 0, 0), Vec3(0.01, 0.07, 0.07)));
  s.bodies.push_back(box_body("side_c", c + Vec3(0, 0.06, 0), Vec3(0.07, 0.01, 0.07)));
  s.bodies.push_back(box_body("side_d", c - Vec3(0, 0.06, 0), Vec3(0.07, 0.01, 0.07)));
  lwm::GripperScene scene(s, ball(), {});
  lwm::PathPlannerOptions o;
  o.planner = "RRT";
  o.time_limit = 0.3;
  o.clearance = 0;
  lwm::PathPlanResult r = lwm::plan_path(scene, Vec3(-0.15, 0, 0.15), c, kBounds, o);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, lwm::PathPlanStatus::approximate_solution);
  EXPECT_TRUE(r.path.empty());
  EXPECT_NE(r.error.find("approximate"), std::string::npos) << r.error;
  EXPECT_GT(r.goal_gap, 0.03);

  o.allow_approximate = true;
  r = lwm::plan_path(scene, Vec3(-0.15, 0, 0.15), c, kBounds, o);
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.status, lwm::PathPlanStatus::approximate_solution);
  EXPECT_GT(r.goal_gap, 0.03);
}

TEST(PathPlanner, CollidingStartIsReportedVerbatimWithTheBody) {
  lwm::GripperScene scene(wall_scene(), ball(), {});
  lwm::PathPlanResult r = lwm::plan_path(scene, Vec3(0, 0, 0.1), kGoal, kBounds);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.status, lwm::PathPlanStatus::invalid_start);
  EXPECT_NE(r.error.find("with wall"), std::string::npos) << r.error;
  // Ignored bodies do not count.
  lwm::GripperScene open(wall_scene(), ball(), {"wall"});
  r = lwm::plan_path(open, kStart, kGoal, kBounds);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.path.size(), 2u) << "nothing in the way: the straight line";
}

TEST(PathPlanner, SameSeedSamePathDifferentSeedDifferentPath) {
  lwm::GripperScene scene(wall_scene(), ball(), {});
  lwm::PathPlannerOptions o;
  o.simplify = false;  // the raw tree path shows the random samples
  o.seed = 7;
  const lwm::PathPlanResult a = lwm::plan_path(scene, kStart, kGoal, kBounds, o);
  lwm::plan_path(scene, kGoal, kStart, kBounds, o);  // another plan in between changes nothing
  const lwm::PathPlanResult b = lwm::plan_path(scene, kStart, kGoal, kBounds, o);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(a.path, b.path);
  o.seed = 8;
  const lwm::PathPlanResult c = lwm::plan_path(scene, kStart, kGoal, kBounds, o);
  ASSERT_TRUE(c.ok);
  EXPECT_NE(a.path, c.path);

  // An anytime planner is repeatable only with an iteration cap.
  o.planner = "RRTstar";
  o.simplify = true;
  o.time_limit = 30;
  o.max_iterations = 1500;
  const lwm::PathPlanResult d = lwm::plan_path(scene, kStart, kGoal, kBounds, o);
  const lwm::PathPlanResult e = lwm::plan_path(scene, kStart, kGoal, kBounds, o);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.path, e.path);
}

TEST(PathPlanner, ClearanceKeepsThePathAwayFromTheWall) {
  lwm::GripperScene scene(wall_scene(), ball(), {});
  lwm::PathPlannerOptions o;
  o.clearance = 0.02;
  const lwm::PathPlanResult r = lwm::plan_path(scene, kStart, kGoal, kBounds, o);
  ASSERT_TRUE(r.ok) << r.error;
  const std::vector<lwm::Shape> grown = lwm::inflate(ball(), 0.019);
  std::vector<Vec3> dense;
  for (std::size_t i = 1; i < r.path.size(); ++i)
    for (int k = 0; k < 50; ++k) dense.push_back(r.path[i - 1] + (r.path[i] - r.path[i - 1]) * (k / 50.0));
  for (const Vec3& p : dense) {
    if ((p - kStart).norm() < o.clearance_taper || (p - kGoal).norm() < o.clearance_taper) continue;
    bool near_wall = false;
    for (const auto& c : scene.contacts(grown, p)) near_wall |= c.body_b == "wall";
    EXPECT_FALSE(near_wall) << "closer than the clearance at " << p.transpose();
  }
}

TEST(Detour, SplicesAPlannedPathIntoTheRemainingWaypoints) {
  lwm::GripperScene scene(wall_scene(), ball(), {});
  lwm::State now;
  now.ee = kStart;
  lwm::Trajectory w(4);
  w[0].ee = kStart;
  w[1].ee = Vec3(-0.1, 0, 0.05);  // still on the near side
  w[2].ee = kGoal;                // across the wall
  w[2].gripper = 1.0;
  w[3].ee = kGoal + Vec3(0.05, 0, 0);
  w[3].gripper = 1.0;
  lwm::DetourResult d = lwm::detour_waypoints(scene, now, w, 1, kBounds);
  ASSERT_TRUE(d.ok) << d.note;
  EXPECT_EQ(d.detours, 1);
  EXPECT_EQ(d.dropped, 0);
  EXPECT_FALSE(d.escaped);
  EXPECT_EQ(d.waypoints.front().ee, now.ee);
  EXPECT_EQ(d.waypoints[1].ee, w[1].ee);
  EXPECT_EQ(d.waypoints.back().ee, w[3].ee);
  EXPECT_GT(d.waypoints.size(), 4u);
  std::vector<Vec3> path;
  for (const auto& p : d.waypoints) path.push_back(p.ee);
  EXPECT_FALSE(scene.sweep(path, 0.002).hit);
  // Detour points keep the closure of the waypoint before them; the waypoints keep their own.
  for (std::size_t i = 2; i + 2 < d.waypoints.size(); ++i) EXPECT_EQ(d.waypoints[i].gripper, 0.0);
  EXPECT_EQ(d.waypoints[d.waypoints.size() - 2].gripper, 1.0);
  EXPECT_NE(d.note.find("detour around wall to waypoint 2"), std::string::npos) << d.note;
}

TEST(Detour, EscapesFromInsideAnObstacleAndDropsWaypointsInCollision) {
  lwm::GripperScene scene(wall_scene(), ball(), {});
  lwm::State now;
  now.ee = Vec3(0, 0, 0.205);  // the ball sunk into the top of the wall
  lwm::Trajectory w(3);
  w[0].ee = now.ee;
  w[1].ee = Vec3(0.0, 0, 0.1);  // inside the wall: dropped
  w[2].ee = kGoal;
  lwm::DetourResult d = lwm::detour_waypoints(scene, now, w, 1, kBounds);
  ASSERT_TRUE(d.ok) << d.note;
  EXPECT_TRUE(d.escaped);
  EXPECT_EQ(d.dropped, 1);
  EXPECT_GT(d.waypoints[1].ee.z(), now.ee.z()) << "escapes upwards first";
  EXPECT_FALSE(scene.collides(d.waypoints[1].ee));
  // A final waypoint inside the wall cannot be repaired.
  w[2].ee = Vec3(0.0, 0.1, 0.1);
  d = lwm::detour_waypoints(scene, now, w, 1, kBounds);
  EXPECT_FALSE(d.ok);
  EXPECT_NE(d.note.find("the last waypoint 2"), std::string::npos) << d.note;
}

TEST(GripperScene, ToleranceForgivesGrazingAndPaddingGrows) {
  lwm::GripperScene scene(wall_scene(), ball(), {});
  const Vec3 graze(-0.02 - 0.02 + 0.001, 0, 0.1);  // 1 mm into the wall's face
  EXPECT_FALSE(scene.collides(graze)) << "1 mm is within the 2 mm tolerance";
  EXPECT_TRUE(scene.collides(graze + Vec3(0.005, 0, 0)));
  lwm::GripperSceneOptions o;
  o.padding = 0.01;
  lwm::GripperScene padded(wall_scene(), ball(), {}, o);
  EXPECT_TRUE(padded.collides(graze - Vec3(0.005, 0, 0)));
  const lwm::Box b = scene.body_box("wall");
  EXPECT_NEAR(b.lo.x(), -0.02, 1e-12);
  EXPECT_NEAR(b.hi.z(), 0.2, 1e-12);
}

TEST(GripperScene, LeavingAStartContactIsNotACollision) {
  lwm::GripperScene scene(wall_scene(), ball(), {});
  const Vec3 in(-0.025, 0, 0.1);  // 1.5 cm into the wall's face
  EXPECT_TRUE(scene.sweep({in, Vec3(-0.15, 0, 0.1)}, 0.005).hit);
  EXPECT_FALSE(scene.sweep({in, Vec3(-0.15, 0, 0.1)}, 0.005, true).hit);
  // Once free, the same body counts again.
  lwm::PathHit h = scene.sweep({in, Vec3(-0.15, 0, 0.1), Vec3(0, 0, 0.1)}, 0.005, true);
  EXPECT_TRUE(h.hit);
  EXPECT_EQ(h.index, 2);
}
