// The Meta-World tasks that carry an object out of or into a fixture (pick-out-of-hole,
// shelf-place, peg-unplug-side, disassemble) through the family plugin, as the runner loads them:
// where the reset puts object, fixture and goal over many seeds, the success rule on constructed
// states (the object teleported about the goal) and against the observation on every step of real
// episodes, and the reference programs succeeding through the whole LWM pipeline with the object
// held between the pads. Ranges and offsets are the tasks' own (metaworld/task_ranges.hpp); the
// rest is written from docs/metaworld-definitions.md, and the scene files.
#include <lwm/episode_runner.hpp>
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "metaworld/task_ranges.hpp"
#include "support/param_name.hpp"
#include "support/plugins.hpp"
#include "support/reference_episodes.hpp"

namespace {

using lwm::Vec3;
namespace mw = lwm::metaworld;

std::unique_ptr<lwm::Task> make(const std::string& name) { return lwm_test::make_task("metaworld/" + name); }

Vec3 obj(const Eigen::VectorXd& o) { return o.segment<3>(4); }
Vec3 goal(const Eigen::VectorXd& o) { return o.segment<3>(36); }

lwm::PhysicsWorld& world_of(lwm::Task& t) { return *const_cast<lwm::PhysicsWorld*>(t.physics()); }
Vec3 body_at(const lwm::Task& t, const std::string& name) {
  const lwm::PhysicsWorld& w = *t.physics();
  return w.body_pose(w.body_id(name)).pos;
}

struct Case {
  std::string name;
  std::string body;        ///< the free body carried
  Vec3 obj_from_body;      ///< the object point from that body's origin (lying as at the start)
  /// The body's start from the reset's state, and the box it must lie in.
  Vec3 lo, hi;
  /// Checks the goal and the fixture against the body's start (the reset's relations).
  std::function<void(const lwm::Task&, const Vec3& body, const Vec3& goal)> relations;
  /// Meta-World's rule on the observation.
  std::function<bool(const Eigen::VectorXd&)> rule;
  /// Where to put the object point to test the rule: (just inside, just outside) of it.
  std::function<Vec3(const Vec3& goal, bool inside)> probe;
  double travel;           ///< the object moves at least this far in a success
};

std::vector<Case> cases() {
  auto radius = [](double r) {
    return [r](const Eigen::VectorXd& o) { return (obj(o) - goal(o)).norm() <= r; };
  };
  auto around = [](double r) {  // beside the goal along -y, either side of the radius
    return [r](const Vec3& g, bool inside) { return Vec3(g - Vec3(0, r + (inside ? -0.005 : 0.005), 0)); };
  };
  std::vector<Case> c;
  const mw::DrawnRanges& hole = mw::kPickOutOfHole;
  c.push_back({"pick-out-of-hole", "puck", Vec3::Zero(), hole.object.lo - Vec3(0, 0, 1e-3),
               hole.object.hi + Vec3(0, 0, 1e-3),
               [](const lwm::Task&, const Vec3&, const Vec3& g) {
                 for (int i = 0; i < 3; ++i) {
                   EXPECT_GE(g[i], mw::kPickOutOfHole.goal.lo[i]);
                   EXPECT_LE(g[i], mw::kPickOutOfHole.goal.hi[i]);
                 }
               },
               radius(hole.success), around(hole.success), 0.1});
  const mw::DrawnRanges& shelf = mw::kShelfPlace;
  c.push_back({"shelf-place", "block", Vec3::Zero(), shelf.object.lo - Vec3(0, 0, 1e-3),
               shelf.object.hi + Vec3(0, 0, 1e-3),
               [](const lwm::Task& t, const Vec3& b, const Vec3& g) {
                 for (int i = 0; i < 3; ++i) {
                   EXPECT_GE(g[i], mw::kShelfPlace.goal.lo[i]);
                   EXPECT_LE(g[i], mw::kShelfPlace.goal.hi[i]);
                 }
                 EXPECT_GE((b - g).head<2>().norm(), mw::kShelfPlace.apart - 1e-3);
                 EXPECT_LT((body_at(t, "shelf") - (g - mw::kShelfGoal)).norm(), 1e-9) << "the shelf under the goal";
               },
               radius(shelf.success), around(shelf.success), 0.2});
  const mw::FixtureRanges& unplug = mw::kPegUnplugSide;
  c.push_back({"peg-unplug-side", "plug", mw::kPlugEnd, unplug.fixture.lo + mw::kPlugInSocket - Vec3(0, 0, 2e-3),
               unplug.fixture.hi + mw::kPlugInSocket + Vec3(0, 0, 1e-3),
               [](const lwm::Task& t, const Vec3& plug, const Vec3& g) {
                 const Vec3 socket = body_at(t, "socket");
                 EXPECT_LT((plug - socket - mw::kPlugInSocket).norm(), 2e-3) << "the plug in its socket";
                 EXPECT_LT((g - socket - mw::kPlugInSocket - mw::kPlugGoal).norm(), 1e-9);
               },
               radius(unplug.success),
               [r = unplug.success](const Vec3& g, bool inside) {  // beyond the goal, clear of the hand
                 return Vec3(g + Vec3(0, r + (inside ? -0.005 : 0.005), 0));
               },
               0.04});
  // disassemble: the nut lies on the table around the peg; the rule is obj's height above the goal.
  c.push_back({"disassemble", "RoundNut", Vec3(0.13, 0, 0), mw::kDisassemble.object.lo - Vec3(0, 0, 0.007),
               mw::kDisassemble.object.hi,
               [](const lwm::Task& t, const Vec3& nut, const Vec3& g) {
                 const Vec3 peg = body_at(t, "peg");
                 EXPECT_LT((peg - Vec3(nut.x(), nut.y(), 0.0)).norm(), 1e-3) << "the peg through the nut";
                 EXPECT_NEAR(g.z(), mw::kDisassemble.object.lo.z() + mw::kDisassembleLift.z(), 1e-9);
                 EXPECT_LT((g - nut).head<2>().norm(), 1e-3);
               },
               [](const Eigen::VectorXd& o) { return obj(o).z() > goal(o).z(); },
               [](const Vec3& g, bool inside) { return Vec3(g + Vec3(0.13, 0.1, inside ? 0.005 : -0.005)); },
               0.14});
  return c;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Carry : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(Carry, ResetPlacesObjectFixtureAndGoal) {
  const Case& c = GetParam();
  auto task = make(c.name);
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Eigen::VectorXd o = task->reset(seed);
    const lwm::State s = task->state();
    const Vec3 body = body_at(*task, c.body);
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(body[i], c.lo[i] - 1e-3) << "axis " << i;
      EXPECT_LE(body[i], c.hi[i] + 1e-3) << "axis " << i;
    }
    EXPECT_LT((s.obj - body - c.obj_from_body).norm(), 3e-3) << "the object point on the body";
    c.relations(*task, body, s.goal);
    EXPECT_LT((obj(o) - s.obj).norm(), 1e-12);
    EXPECT_LT((goal(o) - s.goal).norm(), 1e-12);
    EXPECT_FALSE(c.rule(o)) << "nothing is done at the start";
  }
}

TEST_P(Carry, RuleFollowsTheObject) {
  // The carried body teleported so that its object point is just inside and just outside the
  // rule's bound: success follows the rule on the observation.
  const Case& c = GetParam();
  auto task = make(c.name);
  lwm::PhysicsWorld& w = world_of(*task);
  for (const bool inside : {true, false}) {
    task->reset(3);
    const Vec3 where = c.probe(task->state().goal, inside);
    lwm::Pose p;
    p.pos = where - c.obj_from_body;
    w.set_body_pose(w.body_id(c.body), p);
    const lwm::StepResult r = task->step(lwm::Action::Zero(4));
    EXPECT_EQ(r.success, c.rule(r.obs)) << (inside ? "inside" : "outside");
    EXPECT_EQ(r.success, inside) << "object at " << obj(r.obs).transpose() << ", goal " << goal(r.obs).transpose()
                                 << ", put at " << where.transpose();
  }
}

TEST_P(Carry, ReferenceProgramMeetsTheRule) {
  const Case& c = GetParam();
  auto task = make(c.name);
  const int episodes = 6;
  const int successes = lwm_test::check_reference_episodes(
      *task, episodes, [&](const lwm_test::Recorder& rec, std::size_t t) { return c.rule(rec.steps[t].obs); },
      [&](const lwm_test::Recorder& rec) {
        EXPECT_GT((rec.states.back().obj - rec.start.obj).norm(), c.travel) << "the object travelled";
        EXPECT_EQ(rec.steps.back().info.at("grasped"), 1.0) << "held between the pads";
      });
  EXPECT_GE(successes, episodes - 1);
}

INSTANTIATE_TEST_SUITE_P(MetaWorld, Carry, ::testing::ValuesIn(cases()), lwm_test::ParamName());
