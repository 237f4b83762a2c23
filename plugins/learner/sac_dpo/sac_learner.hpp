#pragma once
// The training loop of learner/sac_dpo, behind a torch-free interface: options parsed from the
// plugin's parameters, and learn(), which builds the buffers from the planner's demonstrations,
// trains the BC expert, warms the critic up, then interacts with the task until the budget of
// environment steps is spent, evaluating, checkpointing and exporting the actor on the way.
#include <lwm/param_table.hpp>
#include <lwm/stage.hpp>

#include "sac_options.hpp"

#include <string>
#include <type_traits>

namespace lwm::sac {

/// An option's default from its text in LWM_SAC_OPTIONS.
template <class T>
T option_default(const char* text) {
  if constexpr (std::is_same_v<T, std::string>) return text;
  else if constexpr (std::is_same_v<T, bool>) return std::string(text) == "true";
  else if constexpr (std::is_integral_v<T>) return static_cast<T>(std::stol(text));
  else return std::stod(text);
}

/// Every option of the learner, one field per row of LWM_SAC_OPTIONS (sac_options.hpp), with
/// the manifest's defaults.
struct LearnerOptions {
#define LWM_SAC_FIELD(name, type, def, range, fp, doc) type name = option_default<type>(def);
#define LWM_SAC_NOSEP()
  LWM_SAC_OPTIONS(LWM_SAC_FIELD, LWM_SAC_NOSEP)
#undef LWM_SAC_FIELD
#undef LWM_SAC_NOSEP
  int progress_every = 0;  ///< learner steps between progress calls (0: about 1/200 of the budget); not an option
};

/// The plugin's parameters, one per row of LWM_SAC_OPTIONS: its manifest, parsing and ranges.
const ParamTable<LearnerOptions>& options_table();
/// Reads and checks the plugin's parameters, the rules between them included; throws
/// lwm::ParamError naming a bad one.
LearnerOptions parse_options(const Params& params);
/// The options that change results, as text (checkpoints refuse to resume under other ones).
std::string fingerprint(const LearnerOptions& options);

/// Runs the whole learning phase of a unit. Throws lwm::Error (or a torch error) on problems, and
/// lets a throw from request.progress through, which tests use to stop a run as a kill would; the
/// plugin turns throws into LearnResult::error.
LearnResult learn(const LearnerOptions& options, const LearnRequest& request);

/// File names inside request.checkpoint_dir.
inline constexpr const char* kCheckpointFile = "learner.pt";
inline constexpr const char* kPolicyFile = "policy.pt";

}  // namespace lwm::sac
