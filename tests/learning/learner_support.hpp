#pragma once
// What the learner tests share: a fresh checkpoint folder, small learner options per method, a
// way to stop a run midway (Stop), and
// a learning request on a task with its demonstrations.
#include "sac_learner.hpp"

#include <lwm/stage.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace lwm::sac::testing {

namespace fs = std::filesystem;

/// Thrown from a progress callback to stop a run midway, as a kill would.
struct Stop : std::runtime_error {
  Stop() : std::runtime_error("stopped by the test") {}
};

inline fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("lwm-learning-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

/// "sac", "dpo", "bc", "dpo-dagger" (dpo with the point task's oracle relabelling) or
/// "dpo-noisy" (dpo with noise-injected oracle demonstrations), "dpo-ensemble" (an expert of three
/// networks, IBRL and the actor fitted to it), "dpo-distil" (the same ensemble distilled into one)
/// or "dpo-select" (the same ensemble, its most successful member kept), "dpo-chunk" (an expert of
/// 8-action chunks fitted to the planner's and noisy episodes, with IBRL and the actor from it).
inline LearnerOptions small(const std::string& variant) {
  const std::string method = variant.substr(0, variant.find('-'));
  LearnerOptions o;
  o.method = method;
  o.dagger = variant == "dpo-dagger";
  if (variant == "dpo-noisy" || variant == "dpo-chunk") o.noisy_demos = 3;
  if (variant == "dpo-chunk") {
    o.expert_chunk = 8;
    o.ibrl = true;
    o.actor_from_expert = true;
  }
  if (variant == "dpo-ensemble" || variant == "dpo-distil" || variant == "dpo-select") {
    o.expert_ensemble = 3;
    o.expert_distil = variant == "dpo-distil";
    o.expert_select = variant == "dpo-select" ? 2 : 0;
    o.ibrl = true;
    o.actor_from_expert = true;
  }
  o.hidden = 32;
  o.batch = 32;
  o.learning_starts = method == "sac" ? 60 : 0;
  o.bc_epochs = 5;
  o.critic_warmup_steps = 20;
  o.eval_every = 100;
  o.eval_episodes = 3;
  o.checkpoint_every = 70;  // not a multiple of the evaluation period nor of episode lengths
  o.progress_every = 1;
  o.utd = 1.5;
  if (method == "dpo") o.target_entropy = "expert";  // measured after BC: must survive a resume
  return o;
}

inline lwm::LearnRequest request(lwm::Task& task, std::vector<lwm::EpisodeTransitions> demos, const fs::path& dir) {
  lwm::LearnRequest r;
  r.task = &task;
  r.used = 0;
  for (const auto& e : demos) r.used += static_cast<long>(e.size());
  r.demonstrations = std::move(demos);
  r.budget = 420;
  r.seed = 9;
  r.checkpoint_dir = dir;
  return r;
}

}  // namespace lwm::sac::testing
