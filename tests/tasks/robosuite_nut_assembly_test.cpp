// The Robosuite nut-assembly tasks through the family plugin: reset ranges (each nut's place and
// yaw, the two apart, the observation's layout, obj on the handle and goal round the peg); the
// success rule on constructed states (a nut round its own peg, not beside it, above it or round
// the other peg; both nuts for nut-assembly); and the reference programs, which carry each nut by
// its handle in the pads and leave it round its peg. Ranges and thresholds are the tasks' own
// (robosuite/task_ranges.hpp).
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "robosuite/task_ranges.hpp"
#include "support/plugins.hpp"
#include "support/reference_episodes.hpp"

namespace {

using lwm::Vec3;
namespace rs = lwm::robosuite;

constexpr int kObject = 11;  // the task's part of the observation starts here
constexpr double kRestZ = rs::kNuts.table_z + rs::kNuts.half_thickness;

std::unique_ptr<lwm::Task> make(const std::string& name) {
  return lwm_test::make_task("robosuite/" + name);
}

// Tests construct states by teleporting bodies; the task's world is otherwise read-only.
lwm::PhysicsWorld& world_of(lwm::Task& task) {
  return *const_cast<lwm::PhysicsWorld*>(task.physics());
}

lwm::Action zero() { return lwm::Action::Zero(7); }

double yaw_of(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

/// The angle from a to b, wrapped to (-pi, pi].
double turn(double a, double b) { return std::remainder(b - a, 2 * M_PI); }

/// Nut i's part of the observation: {nut}_to_eef_pos 0:3, {nut}_to_eef_quat 3:7, {nut}_pos 7:10,
/// {nut}_quat 10:14 (xyzw).
Vec3 nut_pos(const Eigen::VectorXd& o, int i) { return o.segment<3>(kObject + 14 * i + 7); }
Eigen::Quaterniond nut_rot(const Eigen::VectorXd& o, int i) {
  const int k = kObject + 14 * i + 10;
  return Eigen::Quaterniond(o[k + 3], o[k], o[k + 1], o[k + 2]);
}

/// robosuite's on_peg with its release test, from an observation (eef_pos is 0:3).
bool on_peg(const Eigen::VectorXd& o, int i, const rs::NutSpec& nut) {
  const Vec3 c = nut_pos(o, i);
  return std::abs(c.x() - nut.peg_pos.x()) < rs::kNuts.on_peg_xy &&
         std::abs(c.y() - nut.peg_pos.y()) < rs::kNuts.on_peg_xy &&
         c.z() < rs::kNuts.table_z + rs::kNuts.below && (c - o.head<3>()).norm() > rs::kReleased;
}

struct Case {
  const char* task;
  std::vector<const rs::NutSpec*> nuts;
};
// gtest prints a case by its task's name, not as raw bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.task; }

const Case kSquare{"nut-assembly-square", {&rs::kSquareNut}};
const Case kRound{"nut-assembly-round", {&rs::kRoundNut}};
const Case kBoth{"nut-assembly", {&rs::kSquareNut, &rs::kRoundNut}};

/// Puts `nut` at rest with its centre at `centre`, its handle towards -x.
void put(lwm::Task& task, const rs::NutSpec& nut, const Vec3& centre) {
  lwm::PhysicsWorld& w = world_of(task);
  lwm::Pose p;
  p.pos = centre;
  p.rot = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Vec3::UnitZ()));
  w.set_body_pose(w.body_id(nut.name), p);
}

class NutAssembly : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(NutAssembly, ResetPlacesEachNutInItsRangeWithItsHandleTowardsTheRobot) {
  const Case& c = GetParam();
  auto task = make(c.task);
  ASSERT_EQ(task->spec().obs_low.size(), kObject + 14 * static_cast<int>(c.nuts.size()));
  double yaw_lo = 1e9, yaw_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Eigen::VectorXd o = task->reset(seed);
    const lwm::State s = task->state();
    const lwm::PhysicsWorld& w = *task->physics();
    const double held = yaw_of(w.body_pose(w.body_id("panda_hand_tcp")).rot) + M_PI;
    for (std::size_t i = 0; i < c.nuts.size(); ++i) {
      const rs::NutSpec& nut = *c.nuts[i];
      SCOPED_TRACE(nut.name);
      const Vec3 p = nut_pos(o, static_cast<int>(i));
      EXPECT_GE(p.x(), rs::kNuts.x_lo - 1e-3);
      EXPECT_LE(p.x(), rs::kNuts.x_hi + 1e-3);
      EXPECT_GE(p.y(), nut.y_lo - 1e-3);
      EXPECT_LE(p.y(), nut.y_hi + 1e-3);
      EXPECT_NEAR(p.z(), kRestZ, 1e-3) << "resting on the table";
      const double yaw = turn(M_PI, yaw_of(nut_rot(o, static_cast<int>(i))));
      EXPECT_LE(std::abs(yaw), rs::kNuts.yaw + 1e-3) << "the handle towards the robot";
      if (i == 0) {
        yaw_lo = std::min(yaw_lo, yaw);
        yaw_hi = std::max(yaw_hi, yaw);
        y_lo = std::min(y_lo, p.y());
        y_hi = std::max(y_hi, p.y());
      }
      EXPECT_LT((o.segment<3>(kObject + 14 * static_cast<int>(i)) - (p - s.ee)).norm(), 1e-12)
          << "nut to eef";
      // obj: the grip point on the handle's centre line; goal: that point with the nut resting
      // round its peg, the handle along the fingers.
      const double a = yaw_of(w.body_pose(w.body_id(nut.name)).rot);
      const Vec3 out(std::cos(a), std::sin(a), 0.0);  // along the handle
      const Vec3 grip = p + nut.grip * out;
      const int handle = w.site_id(std::string(nut.name) + "_handle");
      ASSERT_GE(handle, 0);
      EXPECT_LT((w.site_position(handle) - (p + nut.handle * out)).norm(), 2e-3)
          << "robosuite's handle site";
      const Vec3 goal = Vec3(nut.peg_pos.x(), nut.peg_pos.y(), kRestZ) +
                        nut.grip * Vec3(std::cos(held), std::sin(held), 0.0);
      if (c.nuts.size() > 1) {
        ASSERT_EQ(s.elements.size(), c.nuts.size());
        EXPECT_EQ(s.elements[i].name, nut.name);
        EXPECT_LT((s.elements[i].obj - grip).norm(), 2e-3);
        EXPECT_LT((s.elements[i].goal - goal).norm(), 1e-3);
      }
      if (i == 0) {
        EXPECT_LT((s.obj - grip).norm(), 2e-3) << "obj: the first nut's grip point";
        EXPECT_LT((s.goal - goal).norm(), 1e-3) << "goal: round the peg, handle along the fingers";
      }
    }
    if (c.nuts.size() == 1) {
      EXPECT_TRUE(s.elements.empty());
    } else {
      EXPECT_GT((nut_pos(o, 0) - nut_pos(o, 1)).head<2>().norm(),
                rs::kSquareNut.radius + rs::kRoundNut.radius)
          << "robosuite's horizontal radii apart";
    }
    const lwm::StepResult r = task->step(zero());
    EXPECT_FALSE(r.success);
    EXPECT_LT(r.reward, 0.1) << "only the reach stage pays at the start";
  }
  EXPECT_GT(yaw_hi - yaw_lo, 1.2 * rs::kNuts.yaw) << "the yaw is drawn";
  EXPECT_GT(y_hi - y_lo, 0.06) << "so is the place";
}

TEST_P(NutAssembly, SuccessIsEveryNutRoundItsOwnPeg) {
  const Case& c = GetParam();
  auto task = make(c.task);
  // Each nut at rest round its own peg, beside it, or round the other nut's peg (both fit).
  for (std::size_t i = 0; i < c.nuts.size(); ++i) {
    const rs::NutSpec& nut = *c.nuts[i];
    const rs::NutSpec& other = &nut == &rs::kSquareNut ? rs::kRoundNut : rs::kSquareNut;
    struct Place {
      const char* what;
      Vec3 centre;
      bool on;
    };
    const Place places[] = {
        {"round its peg", {nut.peg_pos.x(), nut.peg_pos.y(), kRestZ}, true},
        {"beside its peg", {nut.peg_pos.x() - 0.1, nut.peg_pos.y(), kRestZ}, false},
        {"round the other peg", {other.peg_pos.x(), other.peg_pos.y(), kRestZ}, false},
    };
    for (const Place& p : places) {
      SCOPED_TRACE(std::string(nut.name) + " " + p.what);
      task->reset(2);
      put(*task, nut, p.centre);
      lwm::StepResult r;
      for (int t = 0; t < 5; ++t) r = task->step(zero());
      EXPECT_EQ(r.info.at(std::string(nut.name) + "_on_peg"), p.on ? 1.0 : 0.0);
      EXPECT_EQ(r.success, p.on && c.nuts.size() == 1);
      if (p.on) {
        EXPECT_NEAR(r.reward, 1.0 / static_cast<double>(c.nuts.size()), 0.1 / c.nuts.size());
      } else {
        EXPECT_LT(r.reward, 0.1 / c.nuts.size() + 0.01);
      }
    }
    // Above the peg's top, round its axis: not yet (one step; it then falls down the peg).
    task->reset(2);
    put(*task, nut, {nut.peg_pos.x(), nut.peg_pos.y(), 1.0});
    EXPECT_EQ(task->step(zero()).info.at(std::string(nut.name) + "_on_peg"), 0.0);
  }
  if (c.nuts.size() > 1) {
    task->reset(2);
    for (const rs::NutSpec* nut : c.nuts)
      put(*task, *nut, {nut->peg_pos.x(), nut->peg_pos.y(), kRestZ});
    lwm::StepResult r;
    for (int t = 0; t < 5; ++t) r = task->step(zero());
    EXPECT_TRUE(r.success) << "both round their pegs";
    EXPECT_DOUBLE_EQ(r.reward, 1.0);
  }
}

TEST_P(NutAssembly, ReferenceProgramCarriesEachNutByItsHandleOntoItsPeg) {
  const Case& c = GetParam();
  auto task = make(c.task);
  const int episodes = 5;
  const int successes = lwm_test::check_reference_episodes(
      *task, episodes,
      [&c](const lwm_test::Recorder& rec, std::size_t t) {
        const Eigen::VectorXd& o = rec.steps[t].obs;
        for (std::size_t i = 0; i < c.nuts.size(); ++i)
          if (!on_peg(o, static_cast<int>(i), *c.nuts[i])) return false;
        return true;
      },
      [&c](const lwm_test::Recorder& rec) {
        EXPECT_DOUBLE_EQ(rec.steps.back().reward, 1.0);
        for (std::size_t i = 0; i < c.nuts.size(); ++i) {
          SCOPED_TRACE(c.nuts[i]->name);
          // Carried in the pads with its bottom above the pegs' tops (0.95) on the way.
          bool carried = false;
          for (std::size_t t = 0; t < rec.steps.size(); ++t)
            carried |= rec.steps[t].info.at("grasped") == 1.0 &&
                       nut_pos(rec.steps[t].obs, static_cast<int>(i)).z() > 0.96;
          EXPECT_TRUE(carried);
          if (i == 1) {
            // The square nut was round its peg before the round one left the table.
            std::size_t lifted_at = rec.steps.size();
            for (std::size_t t = 0; t < rec.steps.size() && lifted_at == rec.steps.size(); ++t)
              if (nut_pos(rec.steps[t].obs, 1).z() > kRestZ + 0.02) lifted_at = t;
            std::size_t square_at = rec.steps.size();
            for (std::size_t t = 0; t < rec.steps.size() && square_at == rec.steps.size(); ++t)
              if (on_peg(rec.steps[t].obs, 0, *c.nuts[0])) square_at = t;
            EXPECT_LT(square_at, lifted_at);
          }
        }
      });
  EXPECT_GE(successes, episodes - 1);
}

INSTANTIATE_TEST_SUITE_P(Tasks, NutAssembly, ::testing::Values(kSquare, kRound, kBoth),
                         [](const auto& info) {
                           std::string n = info.param.task;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });
