#pragma once
// What the learner's phases share about the task: its action box and episode rules (Env), and
// the episode-seed ranges of the learner's own episodes.
#include <lwm/stage.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace lwm::sac {

// Episode-seed index ranges, apart from the planner's (0, 1, ...): the learner's own episodes and
// the fixed evaluation set, both functions of the run seed only.
inline constexpr int kTrainSeedBase = 1000000;
inline constexpr int kEvalSeedBase = 2000000;
inline constexpr int kNoisyDemoSeedBase = 3000000;
inline constexpr int kSelectSeedBase = 4000000;  ///< select_episodes: validation starts, apart from the evaluation's
inline constexpr int kExpertSelectSeedBase = 5000000;  ///< expert_select: its own validation starts

/// The task with its action box: the actor's [-1, 1] maps affinely onto [low, high].
struct Env {
  Task& task;
  Eigen::VectorXd low, high;
  int horizon = 0;
  bool terminate_on_success = true;
  PlannerOracle* oracle = nullptr;  ///< set with dagger: follows the learner's training episodes
  bool prev_action_input = false;   ///< the networks also see the previous normalised action
  bool time_input = false;          ///< the networks also see the episode's elapsed steps / horizon
  /// hold_unused_channels: the normalised action channels the policy does not choose, and the
  /// value each is held at (the one every planner demonstration gives it).
  std::vector<int> held{};
  Eigen::VectorXd held_value{};

  /// A normalised action with the held channels at their values.
  Eigen::VectorXd hold(Eigen::VectorXd a) const {
    for (int k : held) a[k] = held_value[k];
    return a;
  }

  /// What the inputs add to the observation: act_dim with prev_action_input, 1 with time_input.
  int extra_inputs() const { return (prev_action_input ? static_cast<int>(low.size()) : 0) + (time_input ? 1 : 0); }

  /// What the networks see at a step: the observation; with prev_action_input followed by the
  /// normalised action of the step before (`prev`; empty at an episode's start: zeros); with
  /// time_input then by the steps the episode has taken (`elapsed`, 0 at its reset) / horizon.
  Eigen::VectorXd input(const Eigen::VectorXd& obs, const Eigen::VectorXd& prev, long elapsed) const {
    if (!prev_action_input && !time_input) return obs;
    Eigen::VectorXd x(obs.size() + extra_inputs());
    x.head(obs.size()) = obs;
    if (prev_action_input)
      x.segment(obs.size(), low.size()) = prev.size() == low.size() ? prev : Eigen::VectorXd::Zero(low.size());
    if (time_input) x[x.size() - 1] = static_cast<double>(elapsed) / static_cast<double>(horizon);
    return x;
  }

  /// The std floors of normalise_obs, one per input: with `share` > 0, that share of each input's
  /// declared range (the task's obs_high - obs_low; 2 for a previous-action input, 1 for the time
  /// input), and `floor` where a range is not positive and finite or the task declares no bounds
  /// for its `obs_dim` observations; with `share` 0, `floor` for every input.
  Eigen::VectorXd std_floors(int obs_dim, double share, double floor) const {
    const TaskSpec& spec = task.spec();
    const bool declared = spec.obs_low.size() == obs_dim && spec.obs_high.size() == obs_dim;
    Eigen::VectorXd range(obs_dim + extra_inputs());
    range.head(obs_dim) = declared ? Eigen::VectorXd(spec.obs_high - spec.obs_low)
                                   : Eigen::VectorXd::Constant(obs_dim, std::numeric_limits<double>::quiet_NaN());
    if (prev_action_input) range.segment(obs_dim, low.size()).setConstant(2.0);
    if (time_input) range[range.size() - 1] = 1.0;
    Eigen::VectorXd out(range.size());
    for (Eigen::Index k = 0; k < range.size(); ++k)
      out[k] = share > 0 && std::isfinite(range[k]) && range[k] > 0 ? share * range[k] : floor;
    return out;
  }

  Eigen::VectorXd to_box(const Eigen::VectorXd& a) const {
    return low + (a.array() + 1.0).matrix().cwiseProduct(high - low) * 0.5;
  }
  Eigen::VectorXd to_unit(const Eigen::VectorXd& a) const {
    Eigen::VectorXd y = (2.0 * a - low - high).cwiseQuotient(high - low);
    return y.cwiseMax(-1.0).cwiseMin(1.0);
  }
  /// How a step that made an episode `length` long is recorded: an end by success (with
  /// terminate_on_success) or a physics fault terminates it, the horizon truncates it.
  Transition recorded(const StepResult& r, long length) const {
    Transition t;
    t.terminated = r.terminated || r.physics_fault || (r.success && terminate_on_success);
    t.truncated = r.truncated || (horizon > 0 && length >= horizon);
    t.success = r.success;
    return t;
  }
  bool ends(const StepResult& r, long length) const {
    return r.terminated || r.truncated || r.physics_fault || (horizon > 0 && length >= horizon) ||
           (r.success && terminate_on_success);
  }
};

}  // namespace lwm::sac
