#include <lwm/unit.hpp>

#include <chrono>
#include <ctime>

namespace lwm {

namespace {

std::string now_iso8601() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

RunReport run_unit(PluginHost& host, const PipelineConfig& config, const UnitOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  RunReport report;
  report.started_at = now_iso8601();
  report.pipeline_name = config.name;
  report.pipeline_file = config.file;
  report.run = config.run_config;
  report.effective_pipeline = effective_pipeline_xml(config, host);

  const std::string& full = config.task.value;
  if (full.empty()) throw Error("no task given: use --task family/name or <task name=...> in the pipeline");
  const std::string family_name = full.substr(0, full.find('/'));
  const std::string task_name = full.substr(full.find('/') + 1);
  std::map<std::string, std::string> task_options;
  for (const auto& [k, s] : config.task_options) task_options[k] = s.value;

  // Declared before the task: the task's code lives in the family's library.
  auto family = host.create<TaskFamily>("family", family_name, task_options);
  std::unique_ptr<Task> task = family->make_task(task_name);
  report.task = task->spec();
  report.plugins.emplace_back("family", host.find("family", family_name));

  auto make = [&](const std::string& slot, auto& out) {
    using T = typename std::decay_t<decltype(out)>::element_type;
    const StageConfig& st = config.stages.at(slot);
    out = host.create<T>(slot, st.plugin, config.values(slot));
    report.plugins.emplace_back(slot, host.find(slot, st.plugin));
  };
  const bool learn = config.stages.count("learner") != 0;
  std::vector<EpisodeTransitions> demonstrations;
  long used = 0;
  std::shared_ptr<PlannerOracle> oracle;
  if (config.stages.count("world_model")) {
    Stages stages;
    make("world_model", stages.world_model);
    make("codespace", stages.codespace);
    make("upsample", stages.upsample);
    make("action", stages.action);
    if (config.stages.count("feedback")) make("feedback", stages.feedback);
    if (config.stages.count("replan")) make("replan", stages.replan);
    EpisodeRunner runner(*task, stages, config.run_config);
    report.program = runner.prepare();
    for (int e = 0; e < config.run_config.episodes; ++e) {
      EpisodeTransitions* record = nullptr;
      if (learn) record = &demonstrations.emplace_back();
      report.episodes.push_back(runner.run_episode(e, record));
      used += report.episodes.back().length;
      if (options.on_episode) options.on_episode(report.episodes.back());
    }
    if (learn) oracle = runner.oracle();
  }
  if (learn) {
    std::shared_ptr<Learner> learner;
    make("learner", learner);
    LearnRequest req;
    req.task = task.get();
    req.demonstrations = std::move(demonstrations);
    req.oracle = oracle;
    req.budget = config.run_config.budget;
    req.used = used;
    req.seed = config.run_config.seed;
    if (!options.out_dir.empty()) req.checkpoint_dir = options.out_dir / "checkpoints";
    req.resume = options.resume;
    req.progress = options.on_progress;
    try {
      report.learning = learner->learn(req);
    } catch (const std::exception& e) {
      report.learning = LearnResult{};
      report.learning->error = std::string("the learner threw: ") + e.what();
    }
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace lwm
