// The episode runner (Algorithm 1 without learning) against in-process fakes: a point "robot"
// whose commanded target moves by the action, and stages whose behaviour the tests choose.
#include <lwm/episode_runner.hpp>

#include <gtest/gtest.h>

#include <set>

using lwm::Action;
using lwm::Vec3;

namespace {

/// A point tool whose commanded target moves 1 cm per unit action and which lags behind it.
class PointTask : public lwm::Task, public lwm::ActionModel {
 public:
  PointTask() {
    spec_.family = "fake";
    spec_.name = "point";
    spec_.horizon = 100;
    spec_.workspace = {Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  }
  int fault_at = -1;   // step at which the physics "blows up"
  int steps = 0;
  const lwm::TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t seed) override {
    steps = 0;
    target_ = tcp_ = Vec3::Zero();
    goal_ = Vec3(0.1 + 0.001 * static_cast<double>(seed % 50), 0.05, 0);
    return Eigen::VectorXd::Zero(3);
  }
  lwm::StepResult step(const Action& a) override {
    target_ += 0.01 * a.head<3>().cwiseMax(-1).cwiseMin(1);
    tcp_ += 0.5 * (target_ - tcp_);
    ++steps;
    lwm::StepResult r;
    r.success = (tcp_ - goal_).norm() < 0.005;
    r.reward = r.success ? 10 : 0;
    r.truncated = steps >= spec_.horizon;
    r.physics_fault = steps == fault_at;
    return r;
  }
  lwm::State state() const override {
    lwm::State s;
    s.ee = tcp_;
    s.goal = goal_;
    return s;
  }
  const lwm::ActionModel& action_model() const override { return *this; }
  int dim() const override { return 4; }
  Vec3 predict_tcp(const Action& a) const override { return target_ + 0.01 * a.head<3>(); }
  Eigen::MatrixXd jacobian(const Action&) const override {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 4);
    J.leftCols<3>() = 0.01 * Eigen::Matrix3d::Identity();
    return J;
  }
  void set_gripper(Action& a, double c) const override { a[3] = 2 * c - 1; }

 private:
  lwm::TaskSpec spec_;
  Vec3 target_, tcp_, goal_;
};

struct FixedWorldModel : lwm::WorldModel {
  bool ok = true;
  lwm::WorldModelReply propose(const lwm::ProgramRequest&) override {
    lwm::WorldModelReply r;
    r.ok = ok;
    r.error = "no model";
    r.program.origin = "fixed";
    return r;
  }
  std::string label() const override { return "fixed"; }
};

/// Goes straight to the goal; throws or fails on chosen calls.
struct StraightFn : lwm::TrajectoryFn {
  int calls = 0;
  std::set<int> throw_on, fail_on;
  lwm::CallResult call(const lwm::State& s) override {
    int k = calls++;
    if (throw_on.count(k)) throw std::runtime_error("boom in call " + std::to_string(k));
    lwm::CallResult r;
    if (fail_on.count(k)) {
      r.feedback = "waypoint 1: bad";
      return r;
    }
    r.ok = true;
    lwm::Waypoint a = s, b = s;
    b.ee = s.goal;
    r.waypoints = {a, b};
    return r;
  }
};

struct FakeCodeSpace : lwm::CodeSpace {
  std::shared_ptr<StraightFn> fn = std::make_shared<StraightFn>();
  lwm::CompileResult compile(const lwm::Program&, const lwm::TaskSpec&) override { return {fn, ""}; }
};

struct Densify : lwm::Upsampler {
  lwm::Trajectory upsample(const lwm::Trajectory& w) const override {
    lwm::Trajectory out;
    for (std::size_t k = 0; k + 1 < w.size(); ++k)
      for (int j = 0; j < 10; ++j) {
        lwm::Waypoint s = w[k];
        s.ee = w[k].ee + (w[k + 1].ee - w[k].ee) * (j / 10.0);
        out.push_back(s);
      }
    out.push_back(w.back());
    return out;
  }
};

struct DeltaPlanner : lwm::ActionPlanner {
  Action plan(const lwm::ActionModel& m, const lwm::State&, const lwm::Waypoint& t) const override {
    Action a = (t.ee - m.predict_tcp(Action::Zero(4))) / 0.01;
    Action out = Action::Zero(4);
    out.head<3>() = a.head<3>() / std::max(1.0, a.head<3>().cwiseAbs().maxCoeff());
    m.set_gripper(out, t.gripper);
    return out;
  }
};

struct Fixture {
  PointTask task;
  std::shared_ptr<FixedWorldModel> wm = std::make_shared<FixedWorldModel>();
  std::shared_ptr<FakeCodeSpace> cs = std::make_shared<FakeCodeSpace>();
  lwm::RunConfig run;
  lwm::EpisodeRunner runner() {
    return lwm::EpisodeRunner(task, {wm, cs, std::make_shared<Densify>(), std::make_shared<DeltaPlanner>()}, run);
  }
};

}  // namespace

TEST(EpisodeRunner, FollowsProgramToSuccessAndStopsThere) {
  Fixture f;
  auto r = f.runner();
  ASSERT_TRUE(r.prepare().ok);
  auto e = r.run_episode(0);
  EXPECT_EQ(e.status, "success");
  EXPECT_TRUE(e.success);
  EXPECT_LT(e.length, 40);
  EXPECT_EQ(e.substates, 11);
  EXPECT_EQ(static_cast<int>(e.executed.size()), e.length + 1);
  EXPECT_LT((e.executed.back() - e.goal).norm(), 0.005);
}

TEST(EpisodeRunner, WithoutEarlyTerminationSuccessIsJudgedAtTheEnd) {
  Fixture f;
  f.run.terminate_on_success = false;
  auto r = f.runner();
  r.prepare();
  auto e = r.run_episode(0);
  EXPECT_EQ(e.length, 100);
  EXPECT_TRUE(e.success);
}

TEST(EpisodeRunner, ProgramFailureAndStageThrowAreRecordedAndTheRunGoesOn) {
  Fixture f;
  f.cs->fn->fail_on = {1};
  f.cs->fn->throw_on = {2};
  auto r = f.runner();
  r.prepare();
  auto e0 = r.run_episode(0), e1 = r.run_episode(1), e2 = r.run_episode(2), e3 = r.run_episode(3);
  EXPECT_EQ(e0.status, "success");
  EXPECT_EQ(e1.status, "program_error");
  EXPECT_EQ(e1.feedback, "waypoint 1: bad");
  EXPECT_EQ(e2.status, "stage_error");
  EXPECT_NE(e2.feedback.find("boom in call 2"), std::string::npos);
  EXPECT_EQ(e3.status, "success");
}

TEST(EpisodeRunner, PhysicsFaultEndsTheEpisodeAsFailed) {
  Fixture f;
  f.task.fault_at = 3;
  auto r = f.runner();
  r.prepare();
  auto e = r.run_episode(0);
  EXPECT_EQ(e.status, "physics_fault");
  EXPECT_FALSE(e.success);
  EXPECT_EQ(e.length, 3);
}

TEST(EpisodeRunner, WorldModelFailureMakesEveryEpisodeAProgramError) {
  Fixture f;
  f.wm->ok = false;
  auto r = f.runner();
  EXPECT_FALSE(r.prepare().ok);
  auto e = r.run_episode(0);
  EXPECT_EQ(e.status, "program_error");
  EXPECT_NE(e.feedback.find("no model"), std::string::npos);
}

TEST(EpisodeRunner, EpisodeSeedsAreDistinctAndStable) {
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) seen.insert(lwm::episode_seed(1, i));
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_EQ(lwm::episode_seed(1, 0), lwm::episode_seed(1, 0));
  EXPECT_NE(lwm::episode_seed(1, 0), lwm::episode_seed(2, 0));
}
