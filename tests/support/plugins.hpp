#pragma once
// Helpers for tests that load the built plugins: one host on the build's plugin folder, tasks
// made by full name (their family kept alive), the reference planner stages, and a task wrapper
// that records an episode.
#include <lwm/episode_runner.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/task.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lwm_test {

inline lwm::PluginHost& host() {
  static lwm::PluginHost h({LWM_PLUGIN_DIR});
  return h;
}

/// The task "family/name", from a family made with `params`. Families must outlive their tasks,
/// so every family made here is kept until the test program ends.
inline std::unique_ptr<lwm::Task> make_task(const std::string& full,
                                            const std::map<std::string, std::string>& params = {}) {
  static std::vector<std::shared_ptr<lwm::TaskFamily>> keep;
  const auto slash = full.find('/');
  keep.push_back(host().create<lwm::TaskFamily>("family", full.substr(0, slash), params));
  return keep.back()->make_task(full.substr(slash + 1));
}

/// The `lwm` pipeline's planner: world_model/reference, codespace/lua, upsample/linear, action/newton.
inline lwm::Stages reference_stages() {
  lwm::Stages s;
  s.world_model = host().create<lwm::WorldModel>("world_model", "reference");
  s.codespace = host().create<lwm::CodeSpace>("codespace", "lua");
  s.upsample = host().create<lwm::Upsampler>("upsample", "linear");
  s.action = host().create<lwm::ActionPlanner>("action", "newton");
  return s;
}

/// Forwards to a task and keeps every step of the current episode.
class Recorder final : public lwm::Task {
 public:
  explicit Recorder(lwm::Task& t) : t_(t) {}
  const lwm::TaskSpec& spec() const override { return t_.spec(); }
  Eigen::VectorXd reset(std::uint64_t seed) override {
    steps.clear();
    states.clear();
    actions.clear();
    initial = t_.reset(seed);
    start = t_.state();
    return initial;
  }
  lwm::StepResult step(const lwm::Action& a) override {
    actions.push_back(a);
    steps.push_back(t_.step(a));
    states.push_back(t_.state());
    return steps.back();
  }
  lwm::State state() const override { return t_.state(); }
  const lwm::ActionModel& action_model() const override { return t_.action_model(); }
  const lwm::PhysicsWorld* physics() const override { return t_.physics(); }

  Eigen::VectorXd initial;  ///< the reset's observation
  lwm::State start;         ///< the state after the reset
  std::vector<lwm::Action> actions;
  std::vector<lwm::StepResult> steps;
  std::vector<lwm::State> states;  ///< after each step

 private:
  lwm::Task& t_;
};

}  // namespace lwm_test
