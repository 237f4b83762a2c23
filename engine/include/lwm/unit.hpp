#pragma once
// A unit is one (task, pipeline, seed) run; it writes one result file.
#include <lwm/pipeline.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/run_report.hpp>

#include <filesystem>
#include <functional>

namespace lwm {

struct UnitOptions {
  std::filesystem::path out_dir;  ///< where checkpoints go (out_dir/checkpoints); empty: none
  bool resume = false;            ///< continue a learner from its newest checkpoint
  /// Writes a replay of every planner episode, and of the learner's evaluation traces, into
  /// out_dir/replays (lwm/replay.hpp, docs/replay-format.md). Needs out_dir.
  bool record = false;
  std::function<void(const EpisodeRecord&)> on_episode;  ///< after each planner episode
  std::function<void(long steps, long budget, const std::string& status)> on_progress;  ///< learner
};

/// Creates the task and every stage named by a validated config and runs it: the planner
/// episodes (world model, code space, upsampler, action planner: the LWM method) when the
/// pipeline has them, then the learner on their transitions when it has one. Plugin or task
/// creation problems, and a feedback stage that cannot watch the task (FeedbackMonitor::prepare),
/// throw (configure time: a parameter at fault is a ConfigError naming where it was set);
/// everything after that is recorded in the report.
RunReport run_unit(PluginHost& host, const PipelineConfig& config, const UnitOptions& options = {});

}  // namespace lwm
