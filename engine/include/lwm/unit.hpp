#pragma once
// A unit is one (task, pipeline, seed) run; it writes one result file.
#include <lwm/pipeline.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/run_report.hpp>

#include <functional>

namespace lwm {

/// Creates the task and every stage named by a validated config, prepares the program and runs
/// the configured episodes. Plugin or task creation problems throw (configure time); everything
/// after that is recorded in the report. `on_episode` is called after each episode.
RunReport run_unit(PluginHost& host, const PipelineConfig& config,
                   const std::function<void(const EpisodeRecord&)>& on_episode = {});

}  // namespace lwm
