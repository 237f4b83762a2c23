#include <lwm/kinds.hpp>
#include <lwm/unit.hpp>

#include <lwm/error.hpp>
#include <lwm/replay.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <optional>

namespace lwm {

namespace {

std::string now_iso8601() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

/// A ConfigError for parameter `key` of a plugin, at where it was set (`settings`; `fallback` when
/// it was left at its default), named `prefix.key`.
[[noreturn]] void throw_at_parameter(const std::map<std::string, Setting>& settings, const Setting& fallback,
                                     const std::string& prefix, const std::string& file, const std::string& key,
                                     const std::string& problem) {
  auto it = settings.find(key);
  const Setting& at = it != settings.end() ? it->second : fallback;
  throw ConfigError(at.origin.empty() ? file : at.origin, at.line, prefix + "." + key, problem);
}

/// Creates a product; a parameter its factory refuses becomes a ConfigError naming where that
/// parameter was set.
template <class T>
std::shared_ptr<T> create_located(PluginHost& host, const std::string& kind, const std::string& name,
                                  const std::map<std::string, Setting>& settings, const Setting& fallback,
                                  const std::string& prefix, const std::string& file) {
  std::map<std::string, std::string> values;
  for (const auto& [k, s] : settings) values[k] = s.value;
  try {
    return host.create<T>(kind, name, values);
  } catch (const PluginParamError& e) {
    throw_at_parameter(settings, fallback, prefix, file, e.key,
                       "plugin " + kind + "/" + name + " refused the value: " + e.problem);
  }
}

/// Where replays go (UnitOptions::record): out_dir/replays, emptied of an earlier run's replays.
std::filesystem::path replay_dir(const UnitOptions& options) {
  if (!options.record) return {};
  if (options.out_dir.empty()) throw Error("recording replays needs a result folder (UnitOptions::out_dir)");
  const std::filesystem::path dir = options.out_dir / "replays";
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec))
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".lwmr") std::filesystem::remove(e.path());
  return dir;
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
  const std::string file = config.file.empty() ? "<pipeline>" : config.file;
  const std::filesystem::path replays = replay_dir(options);

  // Declared before the task: the task's code lives in the family's library.
  const KindInfo& families = kind_info(PluginKind::family);
  const std::string family_kind(families.name);
  auto family = create_located<TaskFamily>(host, family_kind, family_name, config.task_options, config.task,
                                           std::string(families.element), file);
  std::unique_ptr<Task> task = family->make_task(task_name);
  report.task = task->spec();
  report.plugins.emplace_back(family_kind, host.find(family_kind, family_name));

  auto has = [&](PluginKind k) { return config.stages.count(std::string(kind_name(k))) != 0; };
  auto record = [&](PluginKind k) {
    const std::string slot(kind_name(k));
    report.plugins.emplace_back(slot, host.find(slot, config.stages.at(slot).plugin));
  };
  auto make = [&](PluginKind k, auto& out) {
    using T = typename std::decay_t<decltype(out)>::element_type;
    const std::string slot(kind_name(k));
    const StageConfig& st = config.stages.at(slot);
    out = create_located<T>(host, slot, st.plugin, st.params, st.where, slot, file);
    if (k != PluginKind::learner) record(k);  // the learner's entry follows the planner's stages
  };
  const bool learn = has(PluginKind::learner);
  // Every stage is created before the first episode, so that a refused parameter of the learner
  // stops the run at configure time, not after the planner's episodes.
  std::shared_ptr<Learner> learner;
  if (learn) make(PluginKind::learner, learner);
  std::vector<EpisodeTransitions> demonstrations;
  long used = 0;
  std::shared_ptr<PlannerOracle> oracle;
  if (has(PluginKind::world_model)) {
    Stages stages;
    make(PluginKind::world_model, stages.world_model);
    make(PluginKind::codespace, stages.codespace);
    make(PluginKind::upsample, stages.upsample);
    make(PluginKind::action, stages.action);
    if (has(PluginKind::feedback)) make(PluginKind::feedback, stages.feedback);
    if (has(PluginKind::replan)) make(PluginKind::replan, stages.replan);
    // The runner has the feedback stage check the task (configure time): a monitor that cannot
    // watch it stops the run here, before the world model is asked.
    std::optional<EpisodeRunner> made;
    try {
      made.emplace(*task, stages, config.run_config);
    } catch (const ParamError& e) {  // only the feedback stage's prepare() throws there
      if (!stages.feedback) throw;
      const std::string slot(kind_name(PluginKind::feedback));
      const StageConfig& st = config.stages.at(slot);
      throw_at_parameter(st.params, st.where, slot, file, e.key,
                         "plugin " + slot + "/" + st.plugin + ": " + e.problem);
    }
    EpisodeRunner& runner = *made;
    report.program = runner.prepare();
    for (int e = 0; e < config.run_config.episodes; ++e) {
      EpisodeTransitions* record = nullptr;
      if (learn) record = &demonstrations.emplace_back();
      ReplayRecorder recorder;
      report.episodes.push_back(runner.run_episode(e, record, replays.empty() ? nullptr : &recorder));
      if (!replays.empty()) {
        const Replay replay = recorder.finish(report.episodes.back());
        write_replay(replays / replay_file_name(replay), replay);
      }
      used += report.episodes.back().length;
      if (options.on_episode) options.on_episode(report.episodes.back());
    }
    if (learn) oracle = runner.oracle();
  }
  if (learn) {
    record(PluginKind::learner);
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
    // The learned policy's evaluation traces, and the planner's from the same starts, replayed
    // from their actions.
    if (!replays.empty())
      for (std::size_t i = 0; i < report.learning->traces.size(); ++i) {
        const PolicyTrace& trace = report.learning->traces[i];
        for (bool planner : {false, true}) {
          if ((planner ? trace.planner_actions : trace.actions).empty()) continue;
          try {  // a trace that cannot be replayed costs its replay, never the unit's result
            const Replay replay = replay_trace(*task, trace, static_cast<int>(i), planner);
            write_replay(replays / replay_file_name(replay), replay);
          } catch (const std::exception& e) {
            std::fprintf(stderr, "lwm: no replay of learner trace %zu: %s\n", i, e.what());
          }
        }
      }
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace lwm
