// Conformance: every plugin the build ships, and every task of every family, checked against the
// contracts of plugin.hpp, stage.hpp and task.hpp. New plugins and tasks are covered without
// editing this file.
#include <lwm/kinds.hpp>
#include <lwm/physics.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "support/param_name.hpp"
#include "support/plugins.hpp"

namespace {

using lwm_test::host;

std::vector<std::string> all_tasks() {
  std::vector<std::string> out;
  for (const auto& f : host().names("family"))
    for (const auto& t : host().create<lwm::TaskFamily>("family", f)->task_names()) out.push_back(f + "/" + t);
  return out;
}

std::unique_ptr<lwm::Task> make(const std::string& full, std::shared_ptr<lwm::TaskFamily>& keep) {
  keep = host().create<lwm::TaskFamily>("family", full.substr(0, full.find('/')));
  return keep->make_task(full.substr(full.find('/') + 1));
}

}  // namespace

TEST(Conformance, BuildShipsTheFoundationPlugins) {
  for (const char* id : {"family/metaworld", "world_model/reference", "codespace/lua", "upsample/linear",
                         "action/newton"}) {
    std::string s(id);
    EXPECT_NO_THROW(host().find(s.substr(0, s.find('/')), s.substr(s.find('/') + 1))) << id;
  }
  EXPECT_TRUE(host().problems().empty()) << host().problems().front();
}

TEST(Conformance, EveryPluginHasAManifestAndImplementsItsKind) {
  ASSERT_FALSE(host().plugins().empty());
  for (const auto& info : host().plugins()) {
    SCOPED_TRACE(info.id());
    EXPECT_FALSE(info.version.empty());
    EXPECT_FALSE(info.doc.empty());
    for (const auto& p : info.params) {
      EXPECT_FALSE(p.doc.empty()) << p.name;
      EXPECT_TRUE(p.type == "int" || p.type == "double" || p.type == "bool" || p.type == "string") << p.name;
    }
    const lwm::KindInfo* kind = lwm::find_kind(info.kind);
    ASSERT_NE(kind, nullptr) << "the host only lists plugins of the kinds in kinds.hpp";
    std::shared_ptr<lwm::Plugin> product;
    ASSERT_NO_THROW(product = host().create_plugin(info.kind, info.name, {}));  // defaults suffice
    EXPECT_TRUE(kind->implemented_by(*product)) << "does not implement " << kind->interface_name;
    const lwm::PluginInfo* from = lwm::plugin_of(product);
    ASSERT_NE(from, nullptr) << "the product holds its library";
    EXPECT_EQ(from->id(), info.id());
  }
}

TEST(Conformance, TaskSetsListOnlyTheirFamilysTasksOnce) {
  for (const auto& family : host().names("family")) {
    auto f = host().create<lwm::TaskFamily>("family", family);
    const std::vector<std::string> names = f->task_names();
    std::set<std::string> set_names;
    for (const lwm::TaskSet& s : f->task_sets()) {
      SCOPED_TRACE(family + "/" + s.name);
      EXPECT_TRUE(set_names.insert(s.name).second) << "one name per set";
      EXPECT_FALSE(s.doc.empty());
      EXPECT_FALSE(s.tasks.empty());
      EXPECT_EQ(std::set<std::string>(s.tasks.begin(), s.tasks.end()).size(), s.tasks.size()) << "a task once";
      for (const auto& t : s.tasks) EXPECT_NE(std::find(names.begin(), names.end(), t), names.end()) << t;
    }
  }
}

class TaskConformance : public ::testing::TestWithParam<std::string> {};

TEST_P(TaskConformance, SpecIsComplete) {
  std::shared_ptr<lwm::TaskFamily> fam;
  auto task = make(GetParam(), fam);
  const lwm::TaskSpec& s = task->spec();
  EXPECT_EQ(s.full_name(), GetParam());
  EXPECT_GT(s.horizon, 0);
  EXPECT_GT(s.control_dt, 0);
  EXPECT_FALSE(s.description.empty());
  EXPECT_FALSE(s.description_detailed.empty());
  EXPECT_FALSE(s.state_space.empty());
  EXPECT_TRUE((s.workspace.hi.array() > s.workspace.lo.array()).all());
  EXPECT_EQ(s.obs_low.size(), s.obs_high.size());
  EXPECT_EQ(s.action_low.size(), task->action_model().dim());
  EXPECT_TRUE((s.action_low.array() == -1).all() && (s.action_high.array() == 1).all())
      << "actions are normalised to [-1, 1] (task.hpp)";
}

TEST_P(TaskConformance, FeedbackBodiesAreBodiesOfThePhysicsScene) {
  std::shared_ptr<lwm::TaskFamily> fam;
  auto task = make(GetParam(), fam);
  const lwm::TaskSpec& s = task->spec();
  if (s.gripper_bodies.empty() && s.allowed_contacts.empty()) GTEST_SKIP() << "no gripper geometry declared";
  ASSERT_NE(task->physics(), nullptr) << "gripper_bodies and allowed_contacts need Task::physics()";
  for (const auto& b : s.gripper_bodies) EXPECT_GE(task->physics()->body_id(b), 0) << "gripper body " << b;
  for (const auto& b : s.allowed_contacts) EXPECT_GE(task->physics()->body_id(b), 0) << "allowed contact " << b;
}

TEST_P(TaskConformance, RandomActionsKeepShapesBoundsAndFiniteness) {
  std::shared_ptr<lwm::TaskFamily> fam;
  auto task = make(GetParam(), fam);
  const lwm::TaskSpec& s = task->spec();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::uint64_t ep = 0; ep < 2; ++ep) {
    Eigen::VectorXd obs = task->reset(ep);
    ASSERT_EQ(obs.size(), s.obs_low.size());
    int steps = 0;
    for (; steps < s.horizon; ++steps) {
      Eigen::VectorXd a(task->action_model().dim());
      for (int i = 0; i < a.size(); ++i) a[i] = u(rng);
      lwm::StepResult r = task->step(a);
      ASSERT_EQ(r.obs.size(), s.obs_low.size());
      if (r.physics_fault) break;  // allowed, but reported: the episode ends as failed
      ASSERT_TRUE(r.obs.allFinite()) << "step " << steps;
      ASSERT_TRUE(std::isfinite(r.reward));
      for (int i = 0; i < r.obs.size(); ++i) {
        ASSERT_GE(r.obs[i], s.obs_low[i] - 1e-9) << "obs[" << i << "] at step " << steps;
        ASSERT_LE(r.obs[i], s.obs_high[i] + 1e-9) << "obs[" << i << "] at step " << steps;
      }
      lwm::State st = task->state();
      ASSERT_GE(st.obj.z(), s.object_floor_z - 0.005) << "object below the table at step " << steps;
      if (r.terminated || r.truncated) break;
    }
    EXPECT_EQ(steps + 1, s.horizon) << "episodes end at the horizon (truncated)";
  }
}

TEST_P(TaskConformance, SameSeedSameEpisodeBitForBit) {
  std::shared_ptr<lwm::TaskFamily> fam;
  auto a = make(GetParam(), fam);
  auto b = make(GetParam(), fam);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd oa = a->reset(1234), ob = b->reset(1234);
  ASSERT_EQ(oa, ob);
  EXPECT_NE(a->reset(1235), ob) << "a different seed should give a different start";
  oa = a->reset(1234);
  for (int t = 0; t < 60; ++t) {
    Eigen::VectorXd act(a->action_model().dim());
    for (int i = 0; i < act.size(); ++i) act[i] = u(rng);
    lwm::StepResult ra = a->step(act), rb = b->step(act);
    ASSERT_EQ(ra.obs, rb.obs) << "step " << t;
    ASSERT_EQ(ra.reward, rb.reward) << "step " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(AllTasks, TaskConformance, ::testing::ValuesIn(all_tasks()), lwm_test::ParamName());
