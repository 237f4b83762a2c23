#include <lwm/run_report.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using nlohmann::json;

namespace lwm {

RunSummary summarize(const RunReport& r) {
  RunSummary s;
  s.episodes = static_cast<int>(r.episodes.size());
  for (const auto& e : r.episodes) {
    s.successes += e.success ? 1 : 0;
    s.physics_faults += e.status == EpisodeStatus::physics_fault ? 1 : 0;
    s.program_errors += e.status == EpisodeStatus::program_error ? 1 : 0;
    s.replans += e.replans;
    s.replans_ok += e.replans_ok;
    s.feedback += e.feedback_count;
    s.replan_llm_calls += e.llm_calls;
    s.replan_cache_hits += e.cache_hits;
    s.mean_length += e.length;
    s.mean_return += e.ret;
  }
  if (s.episodes > 0) {
    s.success_rate = static_cast<double>(s.successes) / s.episodes;
    s.mean_length /= s.episodes;
    s.mean_return /= s.episodes;
  }
  s.wall_s = r.wall_s;
  return s;
}

std::string summary_table(const RunReport& r) {
  RunSummary s = summarize(r);
  std::ostringstream o;
  o << std::fixed;
  o << "| task | pipeline | episodes | success | mean length | mean return | wall time |\n";
  o << "|---|---|---|---|---|---|---|\n";
  o << "| " << r.task.full_name() << " | " << r.pipeline_name << " | " << s.episodes << " | "
    << std::setprecision(1) << 100.0 * s.success_rate << "% (" << s.successes << "/" << s.episodes
    << ") | " << std::setprecision(1) << s.mean_length << " | " << std::setprecision(2)
    << s.mean_return << " | " << std::setprecision(2) << s.wall_s << " s |\n";
  if (s.physics_faults + s.program_errors > 0)
    o << "(" << s.program_errors << " program errors, " << s.physics_faults << " physics faults)\n";
  if (s.feedback + s.replans > 0)
    o << "(" << s.feedback << " feedback, " << s.replans << " replans, " << s.replans_ok
      << " of them with a new plan)\n";
  if (r.learning) {  // the unit's headline when it learns: the last evaluation of the learned policy
    const LearnResult& l = *r.learning;
    if (!l.ok) o << "learning failed: " << l.error << "\n";
    else if (!l.curve.empty())
      o << "learned policy after " << l.env_steps << " environment steps (" << l.updates
        << " updates), deterministic evaluation: success " << std::setprecision(1)
        << 100.0 * l.curve.back().success_rate << "%, mean length " << l.curve.back().mean_length
        << ", mean return " << std::setprecision(2) << l.curve.back().mean_return << "\n";
  }
  return o.str();
}

namespace {

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

/// Episode paths are most of a result file: they are written to 0.1 mm, enough for figures, so
/// that a batch of hundreds of units stays small enough to commit. Trace actions and gripper
/// closures are written to the same four decimals.
double round4(double x) { return std::round(x * 1e4) / 1e4; }

json path(const std::vector<Vec3>& p) {
  json a = json::array();
  for (const auto& v : p) a.push_back(json::array({round4(v.x()), round4(v.y()), round4(v.z())}));
  return a;
}

/// A planned path is written with at most this many points: a program may return 1,000
/// waypoints that the upsampler turns into 100,000 sub-states, megabytes per episode. A longer
/// path is written thinned to evenly spaced sub-states, its first and last included (the
/// episode's "substates" keeps the full count).
constexpr std::size_t kMaxPlannedPoints = 1000;

json planned_path(const std::vector<Vec3>& p) {
  if (p.size() <= kMaxPlannedPoints) return path(p);
  std::vector<Vec3> thin;
  thin.reserve(kMaxPlannedPoints);
  for (std::size_t k = 0; k < kMaxPlannedPoints; ++k)
    thin.push_back(p[k * (p.size() - 1) / (kMaxPlannedPoints - 1)]);
  return path(thin);
}

json rounded(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(round4(x));
  return a;
}

json rounded(const std::vector<Action>& v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(rounded(std::vector<double>(x.data(), x.data() + x.size())));
  return a;
}

json plugin_json(const PluginInfo& p) {
  return {{"kind", p.kind}, {"name", p.name}, {"version", p.version}, {"path", p.path.string()}};
}

}  // namespace

void write_result_file(const fs::path& file, const RunReport& r) {
  RunSummary s = summarize(r);
  json j;
  j["format"] = "lwm-result-1";
  j["lwm_version"] = LWM_VERSION;
  j["unit"] = {{"task", r.task.full_name()}, {"pipeline", r.pipeline_name}, {"seed", r.run.seed}};
  j["pipeline_file"] = r.pipeline_file;
  j["effective_pipeline"] = r.effective_pipeline;
  j["run"] = {{"episodes", r.run.episodes},
              {"seed", r.run.seed},
              {"budget", r.run.budget},
              {"terminate_on_success", r.run.terminate_on_success},
              {"advance_tolerance", r.run.advance_tolerance},
              {"substate_steps", r.run.substate_steps},
              {"gripper_steps", r.run.gripper_steps},
              {"gripper_still", r.run.gripper_still},
              {"max_replans", r.run.max_replans}};
  json plugins = json::array();
  for (const auto& [slot, p] : r.plugins) {
    json pj = plugin_json(p);
    pj["slot"] = slot;
    plugins.push_back(pj);
  }
  j["plugins"] = plugins;
  j["task"] = {{"family", r.task.family},
               {"name", r.task.name},
               {"horizon", r.task.horizon},
               {"control_dt", r.task.control_dt},
               {"workspace", {vec(r.task.workspace.lo), vec(r.task.workspace.hi)}}};
  j["program"] = {{"ok", r.program.ok},
                  {"world_model", r.program.world_model_label},
                  {"origin", r.program.origin},
                  {"source", r.program.source},
                  {"error", r.program.error},
                  {"llm_calls", r.program.llm_calls},
                  {"cache_hits", r.program.cache_hits}};
  json eps = json::array();
  for (const auto& e : r.episodes) {
    json records = json::array();
    for (const FeedbackRecord& f : e.feedback_records)
      records.push_back({{"kind", to_string(f.feedback.kind)},
                         {"step", f.feedback.step},
                         {"waypoint", f.feedback.waypoint},
                         {"bodies", f.feedback.bodies},
                         {"numbers", f.feedback.numbers},
                         {"text", f.feedback.text},
                         {"replanned", f.replanned},
                         {"replan_ok", f.replan_ok},
                         {"note", f.note},
                         {"waypoints", f.waypoints},
                         {"plan", planned_path(f.plan)},
                         {"program_origin", f.program_origin},
                         {"replan_s", f.replan_s}});
    eps.push_back({{"index", e.index},
                   {"seed", e.seed},
                   {"status", to_string(e.status)},
                   {"success", e.success},
                   {"length", e.length},
                   {"return", e.ret},
                   {"waypoints", e.waypoints},
                   {"substates", e.substates},
                   {"feedback", e.feedback},
                   {"goal", vec(e.goal)},
                   {"planned", planned_path(e.planned)},
                   {"executed", path(e.executed)},
                   {"feedback_records", records},
                   {"feedback_count", e.feedback_count},
                   {"replans", e.replans},
                   {"replans_ok", e.replans_ok},
                   {"llm_calls", e.llm_calls},
                   {"cache_hits", e.cache_hits},
                   {"wall_s", e.wall_s}});
  }
  j["episodes"] = eps;
  if (r.learning) {
    const LearnResult& l = *r.learning;
    json curve = json::array();
    for (const auto& c : l.curve)
      curve.push_back({{"env_steps", c.env_steps},
                       {"success_rate", c.success_rate},
                       {"mean_return", c.mean_return},
                       {"mean_length", c.mean_length},
                       {"episodes", c.episodes}});
    json traces = json::array();
    for (const auto& t : l.traces)
      traces.push_back({{"seed", t.seed},
                        {"success", t.success},
                        {"path", path(t.path)},
                        {"gripper", rounded(t.gripper)},
                        {"object", path(t.object)},
                        {"actions", rounded(t.actions)},
                        {"planned", planned_path(t.planned)},
                        {"planner_path", path(t.planner_path)},
                        {"planner_gripper", rounded(t.planner_gripper)},
                        {"planner_object", path(t.planner_object)},
                        {"planner_actions", rounded(t.planner_actions)},
                        {"planner_success", t.planner_success}});
    j["learning"] = {{"ok", l.ok},           {"error", l.error},     {"env_steps", l.env_steps},
                     {"updates", l.updates}, {"curve", curve},       {"policy_file", l.policy_file.string()},
                     {"stats", l.stats},     {"traces", traces}};
  }
  j["summary"] = {{"episodes", s.episodes},
                  {"successes", s.successes},
                  {"success_rate", s.success_rate},
                  {"mean_length", s.mean_length},
                  {"mean_return", s.mean_return},
                  {"physics_faults", s.physics_faults},
                  {"program_errors", s.program_errors},
                  {"feedback", s.feedback},
                  {"replans", s.replans},
                  {"replans_ok", s.replans_ok},
                  {"replan_llm_calls", s.replan_llm_calls},
                  {"replan_cache_hits", s.replan_cache_hits}};
  j["started_at"] = r.started_at;
  j["wall_s"] = r.wall_s;
  write_file_atomically(file, j.dump() + "\n");  // compact: see path()
}

}  // namespace lwm
