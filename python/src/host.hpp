#pragma once
// The module's one plugin host, and pipeline configurations built the way the CLI builds them
// (tools/cli/lwm.cpp): a pipeline file or name, then --stage / --set style overrides, validated.
#include <lwm/pipeline.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/task.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace lwm::py {

/// Where the host looks: set once by the package's __init__ (lwm/_paths.py) before first use.
struct HostPaths {
  std::vector<std::string> plugin_dirs;  ///< after LWM_PLUGIN_PATH
  std::string assets;                    ///< "" : the engine's default (LWM_ASSETS, the build's)
  std::string config;                    ///< pipelines/ and experiments/; LWM_CONFIG overrides
};
void configure(const HostPaths& paths);

/// The host, created on first use. Every use holds host_mutex() (the host is not thread-safe).
PluginHost& host();
std::mutex& host_mutex();
std::filesystem::path config_dir();

/// Every task of every family, "family/name".
std::vector<std::string> task_names();

/// A family product (cached per family and options) and a task made by it. The task's code lives
/// in the family's library: keep `family` alive as long as the task.
struct MadeTask {
  std::shared_ptr<TaskFamily> family;
  std::unique_ptr<Task> task;
};
/// Throws lwm::Error for a name that is not "family/task", an unknown family or task, or a family
/// option its manifest does not declare.
MadeTask make_task(const std::string& full_name, const std::map<std::string, std::string>& family_options);

/// A pipeline file path, or a name in <config>/pipelines/.
std::filesystem::path resolve_pipeline(const std::string& arg);

/// Loads `pipeline`, applies `stages` ("SLOT=PLUGIN") and `sets` ("SLOT.KEY=VALUE"), and
/// validates the result against the host's manifests.
PipelineConfig pipeline_config(const std::string& pipeline, const std::vector<std::string>& stages,
                               const std::vector<std::string>& sets);

}  // namespace lwm::py
