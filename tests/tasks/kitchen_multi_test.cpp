// kitchen/multi, several Franka Kitchen elements in one episode (docs/kitchen.md, "Multi-stage
// task"), checked against Franka Kitchen's rule computed from the observation rather than the
// task's code: an element is done from the first step its L2 error over OBS_ELEMENT_INDICES is below
// 0.3, the reward is the count of elements done for the first time in that step, success is all
// done. Two bugs of Gymnasium-Robotics' FrankaKitchen have tests of their own: completions that
// survive into the next episode, and a completion record that changes after it was returned.
#include <lwm/episode_runner.hpp>
#include <lwm/error.hpp>
#include <lwm/physics.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>

#include "support/error_of.hpp"
#include "support/plugins.hpp"
#include "support/temp_dir.hpp"

namespace {

using lwm::Vec3;
using lwm_test::Recorder;

/// OBS_ELEMENT_INDICES (full qpos) and OBS_ELEMENT_GOALS (docs/kitchen.md, "Franka Kitchen's
/// definitions"); the kettle by its position.
struct Rule {
  std::vector<int> qpos;
  std::vector<double> goals;
};

const std::map<std::string, Rule>& rules() {
  static const std::map<std::string, Rule> r = {
      {"bottom-burner", {{11, 12}, {-0.88, -0.01}}}, {"top-burner", {{15, 16}, {-0.92, -0.01}}},
      {"light-switch", {{17, 18}, {-0.69, -0.05}}},  {"slide-cabinet", {{19}, {0.37}}},
      {"hinge-cabinet", {{20, 21}, {0.0, 1.45}}},    {"microwave", {{22}, {-0.75}}},
      {"kettle", {{23, 24, 25}, {-0.23, 0.75, 1.62}}},
  };
  return r;
}

// The 59-D observation holds qpos 0..8 at 0..8 and the element qpos 9..29 at 18..38.
double rule_error(const std::string& element, const Eigen::VectorXd& obs) {
  const Rule& r = rules().at(element);
  double sum = 0.0;
  for (std::size_t i = 0; i < r.qpos.size(); ++i) {
    const double e = obs[r.qpos[i] < 9 ? r.qpos[i] : r.qpos[i] + 9] - r.goals[i];
    sum += e * e;
  }
  return std::sqrt(sum);
}

const std::vector<std::string> kStandard = {"microwave", "kettle", "bottom-burner", "light-switch"};

std::unique_ptr<lwm::Task> make_multi(const std::string& elements = "") {
  if (elements.empty()) return lwm_test::make_task("kitchen/multi");
  return lwm_test::make_task("kitchen/multi", {{"elements", elements}});
}

std::vector<std::string> names(const lwm::State& s) {
  std::vector<std::string> out;
  for (const lwm::StateElement& e : s.elements) out.push_back(e.name);
  return out;
}

using lwm_test::error_of;

/// Checks one recorded episode against Franka Kitchen's rule, step by step, after it ended (so
/// a record changed later would show): each element's `.done` is whether its rule has held at
/// any step so far, the reward counts the elements done for the first time, success is all
/// done. Returns the number of elements done.
int check_episode(const Recorder& rec, const std::vector<std::string>& elements) {
  std::vector<bool> done(elements.size(), false);
  for (std::size_t i = 0; i < elements.size(); ++i)
    EXPECT_GE(rule_error(elements[i], rec.initial), 0.3) << elements[i] << " starts unsolved";
  int count = 0;
  for (std::size_t t = 0; t < rec.steps.size(); ++t) {
    const lwm::StepResult& r = rec.steps[t];
    EXPECT_FALSE(r.physics_fault) << "step " << t;
    int newly = 0;
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const double err = rule_error(elements[i], r.obs);
      if (!done[i] && err < 0.3) done[i] = true, ++newly, ++count;
      EXPECT_EQ(r.info.at(elements[i] + ".done"), done[i] ? 1.0 : 0.0) << "step " << t << ", " << elements[i];
      EXPECT_NEAR(r.info.at(elements[i] + ".error"), err, 1e-9) << "step " << t << ", " << elements[i];
    }
    EXPECT_EQ(r.reward, newly) << "step " << t;
    EXPECT_EQ(r.info.at("completed"), count) << "step " << t;
    EXPECT_EQ(r.success, count == static_cast<int>(elements.size())) << "step " << t;
  }
  return count;
}

}  // namespace

TEST(KitchenMulti, StandardListHorizonAndProgramState) {
  auto fam = lwm_test::host().create<lwm::TaskFamily>("family", "kitchen");
  const auto listed = fam->task_names();
  EXPECT_NE(std::find(listed.begin(), listed.end(), "multi"), listed.end());

  auto task = make_multi();
  const lwm::TaskSpec& s = task->spec();
  EXPECT_EQ(s.full_name(), "kitchen/multi");
  EXPECT_EQ(s.horizon, 4 * 280) << "a single element's 280 steps per element";
  EXPECT_EQ(s.allowed_contacts,
            (std::vector<std::string>{"microwave_door", "kettle", "knob_bottom_left", "light_lever"}));
  task->reset(5);
  const lwm::State st = task->state();
  ASSERT_EQ(names(st), kStandard) << "D4RL kitchen-mixed-v0's list, in order";
  EXPECT_TRUE(st.obj.isApprox(st.elements[0].obj)) << "obj is the first element not yet done";
  EXPECT_TRUE(st.goal.isApprox(st.elements[0].goal));
  // Each element's point and goal are those its single-element task reports.
  for (const lwm::StateElement& e : st.elements) {
    auto single = lwm_test::make_task("kitchen/" + e.name);
    single->reset(5);
    const lwm::State one = single->state();
    EXPECT_TRUE(one.elements.empty()) << "single-element tasks keep the four-value state";
    EXPECT_TRUE(one.goal.isApprox(e.goal, 1e-12)) << e.name;
    EXPECT_TRUE(one.obj.isApprox(e.obj, 1e-12)) << e.name << ": same seed, same reset";
  }
}

TEST(KitchenMulti, ElementsOptionChoosesTheListAndRefusesBadOnes) {
  auto two = make_multi("kettle, microwave");
  two->reset(0);
  EXPECT_EQ(names(two->state()), (std::vector<std::string>{"kettle", "microwave"}));
  EXPECT_EQ(two->spec().horizon, 2 * 280);

  const std::string unknown = error_of([] { make_multi("kettle,oven"); });
  EXPECT_NE(unknown.find("unknown element 'oven'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("known: microwave, kettle, light-switch, slide-cabinet, bottom-burner, top-burner, "
                         "hinge-cabinet"),
            std::string::npos)
      << unknown;
  const std::string typo = error_of([] { make_multi("microwave,ketle"); });
  EXPECT_NE(typo.find("did you mean 'kettle'"), std::string::npos) << typo;
  const std::string twice = error_of([] { make_multi("kettle,microwave,kettle"); });
  EXPECT_NE(twice.find("'kettle' is listed twice"), std::string::npos) << twice;
  const std::string empty = error_of([] { make_multi("kettle,,microwave"); });
  EXPECT_NE(empty.find("empty entry"), std::string::npos) << empty;
  const std::string single =
      error_of([] { lwm_test::make_task("kitchen/kettle", {{"elements", "kettle"}}); });
  EXPECT_NE(single.find("is for kitchen/multi"), std::string::npos) << single;
}

TEST(KitchenMulti, ReferenceProgramDoesAllFourAndRecordsStayAsReturned) {
  // The shipped program through the LWM pipeline: every step agrees with Franka Kitchen's rule,
  // checked once the episode is over; both episodes succeed.
  auto task = make_multi();
  Recorder rec(*task);
  lwm::RunConfig run;
  run.seed = 3;
  lwm::EpisodeRunner runner(rec, lwm_test::reference_stages(), run);
  const lwm::ProgramRecord& program = runner.prepare();
  ASSERT_TRUE(program.ok) << program.error;
  for (int ep = 0; ep < 2; ++ep) {
    SCOPED_TRACE("episode " + std::to_string(ep));
    const lwm::EpisodeRecord e = runner.run_episode(ep);
    ASSERT_FALSE(rec.steps.empty()) << e.status << ": " << e.feedback;
    // Gymnasium-Robotics #336: the step infos of one episode shared one completion list that
    // later completions changed. Here each step's info must still show what was done by then.
    EXPECT_EQ(check_episode(rec, kStandard), 4);
    EXPECT_TRUE(e.success) << e.feedback;
    EXPECT_DOUBLE_EQ(e.ret, 4.0) << "one per element";
  }
}

TEST(KitchenMulti, CompletionsDoNotCarryIntoTheNextEpisode) {
  // Gymnasium-Robotics #166: completed tasks stayed completed after reset(). Finish an episode
  // with every element done, keep its last step, reset, and step once without moving.
  auto task = make_multi();
  Recorder rec(*task);
  lwm::RunConfig run;
  run.seed = 8;
  lwm::EpisodeRunner runner(rec, lwm_test::reference_stages(), run);
  ASSERT_TRUE(runner.prepare().ok);
  const lwm::EpisodeRecord e = runner.run_episode(0);
  ASSERT_TRUE(e.success) << e.feedback;
  const lwm::StepResult held = rec.steps.back();
  const lwm::StepResult held_copy = held;
  ASSERT_EQ(held.info.at("completed"), 4.0);

  task->reset(99);
  const lwm::State s = task->state();
  EXPECT_TRUE(s.obj.isApprox(s.elements[0].obj)) << "the first element is the current one again";
  EXPECT_EQ(s.elements[0].name, "microwave");
  lwm::Action zero = lwm::Action::Zero(9);
  const lwm::StepResult r = task->step(zero);
  EXPECT_EQ(r.info.at("completed"), 0.0);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.terminated);
  for (const std::string& name : kStandard) EXPECT_EQ(r.info.at(name + ".done"), 0.0) << name;
  // The record the caller kept from the finished episode is as it was returned.
  EXPECT_EQ(held.info, held_copy.info);
  EXPECT_EQ(held.info.at("completed"), 4.0);
}

TEST(KitchenMulti, AnElementPaysOnceWhenUndoneAndDoneAgain) {
  // A program that opens the slide cabinet past the rule's threshold, pushes it back shut, and
  // opens it again; the list's second element is never touched, so the episode runs to the end
  // of the program. The slide pays 1 the first time only and stays done while shut.
  lwm_test::TempDir dir("lwm-kitchen-multi");
  std::filesystem::create_directories(dir.path() / "kitchen");
  std::ofstream(dir.path() / "kitchen" / "multi.lua") << R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper, elements)
  local h = elements[1].obj            -- the slide cabinet's handle
  local g = { goal[1], goal[2], goal[3] }
  local w = {}
  local function add(x, y, z) w[#w + 1] = { { x, y, z }, { h[1], h[2], h[3] }, g, 1.0 } end
  local side, out = 0.036, 0.07
  add(init_ee[1], init_ee[2], init_ee[3])
  add(h[1] - side, h[2], h[3] + 0.1)
  add(h[1] - side, h[2], h[3])
  add(h[1] - side + 0.14, h[2], h[3])            -- open 0.14 m: done (slide > 0.07)
  add(h[1] - side + 0.14, h[2] - out, h[3])      -- out in front of the handle
  add(h[1] + 0.14 + side, h[2] - out, h[3])      -- round to its +x side
  add(h[1] + 0.14 + side, h[2], h[3])
  add(h[1] + 0.03 + side, h[2], h[3])            -- push it back to about 0.03 m: not done
  add(h[1] + 0.03 + side, h[2] - out, h[3])
  add(h[1] - side - 0.02, h[2] - out, h[3])      -- round to its -x side again
  add(h[1] - side - 0.02, h[2], h[3])
  add(h[1] - side + 0.16, h[2], h[3])            -- open it again: done again
  return w
end
)";
  auto task = make_multi("slide-cabinet,hinge-cabinet");
  Recorder rec(*task);
  lwm::Stages stages = lwm_test::reference_stages();
  stages.world_model =
      lwm_test::host().create<lwm::WorldModel>("world_model", "reference", {{"programs", dir.path().string()}});
  lwm::RunConfig run;
  run.seed = 1;
  lwm::EpisodeRunner runner(rec, stages, run);
  const lwm::ProgramRecord& program = runner.prepare();
  ASSERT_TRUE(program.ok) << program.error;
  const lwm::EpisodeRecord e = runner.run_episode(0);
  ASSERT_FALSE(rec.steps.empty()) << e.feedback;
  // The slide's rule held, then failed, then held again.
  int phase = 0;  // 0 before done, 1 done, 2 undone, 3 done again
  for (const lwm::StepResult& r : rec.steps) {
    const bool holds = rule_error("slide-cabinet", r.obs) < 0.3;
    if (phase % 2 == 0 && holds) ++phase;
    if (phase % 2 == 1 && !holds) ++phase;
  }
  ASSERT_GE(phase, 3) << "the program did not open, shut and reopen the slide";
  EXPECT_EQ(check_episode(rec, {"slide-cabinet", "hinge-cabinet"}), 1);
  EXPECT_DOUBLE_EQ(e.ret, 1.0);
  EXPECT_FALSE(e.success);
}

TEST(KitchenMulti, TheWanderingArmKeepsThePhysicsHealthyForTheWholeEpisode) {
  // The benchmark's smooth wander over the standard list's 1120 steps knocks the kettle onto the
  // floor, where it rolls; without the room's walls (assets/scenes/kitchen/kitchen.xml) it left
  // the floor in episodes 0 and 2 and fell until its speed faulted the physics.
  auto task = make_multi();
  ASSERT_EQ(task->spec().horizon, 1120);
  const lwm::PhysicsWorld* world = task->physics();
  const int kettle = world->body_id("kettle");
  bool fell = false;
  for (std::uint64_t ep = 0; ep < 3; ++ep) {
    task->reset(ep);
    for (int t = 0; t < task->spec().horizon; ++t) {
      lwm::Action a(9);
      for (int i = 0; i < 9; ++i) a[i] = 0.3 * std::sin(0.05 * t + 1.3 * i);
      const lwm::StepResult r = task->step(a);
      ASSERT_FALSE(r.physics_fault) << "episode " << ep << ", step " << t << ": " << world->fault();
    }
    const Vec3 p = world->body_pose(kettle).pos;
    EXPECT_LT(std::max(std::abs(p.x()), std::abs(p.y())), 3.0) << "episode " << ep << ": the kettle left the room";
    EXPECT_GE(p.z(), -0.005) << "episode " << ep;
    fell = fell || p.z() < 1.0;
  }
  EXPECT_TRUE(fell) << "the case this test is about: the kettle on the floor";
}
