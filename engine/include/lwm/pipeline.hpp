#pragma once
// Pipeline files (XML): the task, one plugin per stage slot with its parameters, run parameters.
//
//   <pipeline name="lwm">
//     <task name="metaworld/reach"/>              optional; --task overrides; other attributes are
//                                                 options of the task's family plugin
//     <run episodes="50" seed="0"/>               run parameters (see RunConfig)
//     <world_model plugin="reference"/>           one element per slot; every other attribute
//     <codespace plugin="lua" memory_mb="64"/>    is a parameter of that plugin
//     <upsample plugin="linear" max_step="0.01"/>
//     <action plugin="newton"/>
//   </pipeline>
//
// Errors name the file, the line and the key, and suggest the closest valid name.
#include <lwm/plugin_host.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace lwm {

/// Stage slots in pipeline order. The first four (the planner) come together; a pipeline has
/// the planner, a learner, or both.
const std::vector<std::string>& stage_slots();
const std::vector<std::string>& required_stage_slots();

struct Setting {
  std::string value;
  int line = 0;                 ///< 0: not from the file
  std::string origin;           ///< file path, or "--set"/"--stage" for command-line overrides
};

struct StageConfig {
  std::string plugin;
  Setting where;                                  ///< where the plugin was named
  std::map<std::string, Setting> params;
};

/// Run parameters with their defaults; `<run>` attributes and `--set run.KEY=VALUE` set them.
struct RunConfig {
  int episodes = 10;
  std::uint64_t seed = 0;
  long budget = 10000;               ///< environment steps, for learning pipelines
  bool terminate_on_success = true;  ///< end an episode at the first step whose success holds
  double advance_tolerance = 0.004;  ///< m: a sub-state counts as reached within this distance
  int substate_steps = 25;           ///< steps spent at most on one sub-state before moving on
  /// steps a sub-state waits at most for the gripper to come within 0.15 of its closure (pads
  /// that stop on an object never reach a closure of 1)
  int gripper_steps = 10;
  /// a gripper pushed the way the sub-state before pushed it has also settled once its closure
  /// moved less than this in a step (pads stopped on an object; 0: off). Pads squeezing an
  /// object they carry chatter by about 0.03 a step, so 0.05 lets a program hold with closure 1
  /// without a wait at every waypoint (docs/learning.md, "Programs hold with closure 1")
  double gripper_still = 0.05;
  int max_replans = 3;               ///< replanner calls per episode at most (feedback pipelines)
};

struct PipelineConfig {
  std::string name;
  std::string file;  ///< the pipeline file, or "" when built in code
  Setting task;      ///< "family/name"
  std::map<std::string, Setting> task_options;
  std::map<std::string, Setting> run;  ///< raw run settings, validated into `run_config`
  RunConfig run_config;
  std::map<std::string, StageConfig> stages;  ///< by slot

  /// Parameters of a stage as plain strings (for PluginHost::create).
  std::map<std::string, std::string> values(const std::string& slot) const;
};

/// Parses a pipeline file. Syntax and structure errors throw ConfigError(file, line, key).
PipelineConfig load_pipeline(const std::filesystem::path& file);

/// Applies command-line overrides: "SLOT=PLUGIN" (--stage) and "SLOT.PARAM=VALUE" (--set, where
/// SLOT may also be "run" or "task"). Malformed overrides throw ConfigError.
void apply_overrides(PipelineConfig& config, const std::vector<std::string>& stage_overrides,
                     const std::vector<std::string>& set_overrides);

/// The run parameters of `config.run`, parsed and range-checked; throws ConfigError naming where
/// a bad value was set. validate_pipeline calls it.
RunConfig run_config_of(const PipelineConfig& config);

/// Checks every plugin name and parameter against the host's manifests and parses the run
/// parameters; throws ConfigError naming file, line and key, with the closest valid name.
void validate_pipeline(PipelineConfig& config, const PluginHost& host);

/// The effective, merged configuration as a pipeline file (loadable again), with every declared
/// parameter written out, defaults included.
std::string effective_pipeline_xml(const PipelineConfig& config, const PluginHost& host);

}  // namespace lwm
