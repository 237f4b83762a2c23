#pragma once
// One environment of the Python module: a task with Gymnasium's episode rules and seeding, and
// the planner (engine/include/lwm/episode_runner.hpp) as an oracle on it. No Python types here,
// so that VectorEnv can step copies in threads without the GIL.
#include "host.hpp"

#include <lwm/episode_runner.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lwm::py {

/// What one step gives back, Gymnasium-style.
struct EnvStep {
  Eigen::VectorXd obs;
  double reward = 0.0;
  bool terminated = false, truncated = false, success = false, physics_fault = false;
  std::map<std::string, double> info;  ///< the task's own info keys
};

/// A planner demonstration: the transitions as the episode runner records them.
struct PlannerEpisode {
  std::uint64_t episode_seed = 0;
  EpisodeTransitions transitions;
  std::vector<Vec3> planned;
  bool success = false;
};

/// The waypoints and sub-states of env.plan().
struct PlanResult {
  Trajectory waypoints, substates;
  std::string origin, source, world_model_label;
};

class EnvCore {
 public:
  /// `seed` (none: a random one) seeds the episode seeds: the k-th reset after it uses
  /// episode_seed(seed, k), the seed of the CLI's k-th planner episode with --seed seed.
  EnvCore(const std::string& name, std::optional<std::uint64_t> seed, bool terminate_on_success,
          const std::map<std::string, std::string>& family_options);
  ~EnvCore();

  const std::string& name() const { return name_; }
  const TaskSpec& spec() const { return task_->spec(); }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return static_cast<int>(task_->spec().action_low.size()); }
  Task& task() { return *task_; }

  /// Starts an episode. `seed` restarts the episode-seed sequence from it; `task_seed` resets the
  /// task with exactly that seed (as result files record episode seeds) and leaves the sequence.
  Eigen::VectorXd reset(std::optional<std::uint64_t> seed, std::optional<std::uint64_t> task_seed = {});
  /// Throws lwm::Error (ValueError in Python) for a wrong-sized or non-finite action, and
  /// StateError before the first reset or after the episode ended.
  EnvStep step(const Eigen::VectorXd& action);
  /// Checks an action without stepping (the message names the problem).
  void check_action(const Eigen::VectorXd& action) const;

  std::uint64_t episode_seed() const { return episode_seed_; }
  int elapsed() const { return elapsed_; }
  bool needs_reset() const { return !started_ || done_; }
  State state() const { return task_->state(); }

  /// The planner used by planner_action() and run_planner(): a pipeline (default "lwm") and its
  /// overrides. Replaces the current planner; the next planner call prepares the new one.
  void set_planner(const std::string& pipeline, const std::vector<std::string>& stages,
                   const std::vector<std::string>& sets);
  /// The action planner's action in the current state; throws PlannerError when there is no
  /// program or no plan for this episode.
  Action planner_action();
  /// Resets (with `seed` as reset() takes it) and runs the planner for one episode, as the CLI's
  /// episode runner does (it ends at the first success unless run.terminate_on_success=false).
  PlannerEpisode run_planner(std::optional<std::uint64_t> seed);
  /// The world model, code space and upsampler of `pipeline` with overrides on the episode's
  /// initial state.
  PlanResult plan(const std::string& pipeline, const std::vector<std::string>& stages,
                  const std::vector<std::string>& sets);
  /// Steps `actions` (rows) from the current state with autoreset, in C++: the bench's C++ step.
  long rollout(const Eigen::MatrixXd& actions);

 private:
  struct Planner;
  void ensure_planner();
  std::uint64_t next_seed();

  std::string name_;
  MadeTask made_;
  Task* task_ = nullptr;
  int obs_dim_ = 0;
  bool terminate_on_success_ = false;
  std::uint64_t seed_base_ = 0;
  int episode_index_ = 0;  ///< the next reset's index in the episode-seed sequence
  std::uint64_t episode_seed_ = 0;
  bool started_ = false, done_ = false;
  int elapsed_ = 0;
  State initial_;
  std::vector<Action> actions_;  ///< this episode's, to restore the task after preparing a planner
  std::unique_ptr<Planner> planner_;
  std::string planner_pipeline_ = "lwm";
  std::vector<std::string> planner_stages_, planner_sets_;
};

/// A Python RuntimeError: a call made in the wrong state (no reset yet, episode over).
class StateError : public Error {
 public:
  using Error::Error;
};
/// The planner has no action here (no program, or none for this state).
class PlannerError : public Error {
 public:
  using Error::Error;
};

}  // namespace lwm::py
