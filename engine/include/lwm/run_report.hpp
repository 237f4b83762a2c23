#pragma once
// One unit's result: what ran (effective config, plugin versions, seeds) and what happened
// (program, per-episode records). Written as one JSON file, atomically.
#include <lwm/atomic_file.hpp>
#include <lwm/episode_runner.hpp>
#include <lwm/plugin_host.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lwm {

struct RunReport {
  TaskSpec task;
  std::string pipeline_name, pipeline_file;
  std::string effective_pipeline;  ///< effective_pipeline_xml()
  RunConfig run;
  std::vector<std::pair<std::string, PluginInfo>> plugins;  ///< (slot or "family", plugin)
  ProgramRecord program;
  std::vector<EpisodeRecord> episodes;  ///< planner episodes
  std::optional<LearnResult> learning;  ///< when the pipeline has a learner
  std::string started_at;  ///< ISO 8601, not deterministic
  double wall_s = 0.0;     ///< not deterministic
};

struct RunSummary {
  int episodes = 0, successes = 0, physics_faults = 0, program_errors = 0;
  int feedback = 0, replans = 0, replans_ok = 0;      ///< summed over episodes
  int replan_llm_calls = 0, replan_cache_hits = 0;  ///< the replanner's, summed over episodes
  double success_rate = 0.0, mean_length = 0.0, mean_return = 0.0, wall_s = 0.0;
};

RunSummary summarize(const RunReport& report);
/// A fixed-width table for the terminal (and Markdown-compatible).
std::string summary_table(const RunReport& report);
/// Writes `file` through write_file_atomically (lwm/atomic_file.hpp): a reader never sees half a
/// file, and a failed write throws lwm::Error with the previous file unchanged.
void write_result_file(const std::filesystem::path& file, const RunReport& report);

}  // namespace lwm
