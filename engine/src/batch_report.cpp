#include <lwm/batch.hpp>

#include <lwm/run_report.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace lwm {

namespace {

struct Samples {
  std::vector<double> success, length, ret;
  long llm_calls = 0, cache_hits = 0, replans = 0;
  double wall_s = 0;
  int failed = 0;
};

void mean_std(const std::vector<double>& v, double& mean, double& sd) {
  mean = sd = 0;
  if (v.empty()) return;
  for (double x : v) mean += x;
  mean /= v.size();
  if (v.size() < 2) return;
  for (double x : v) sd += (x - mean) * (x - mean);
  sd = std::sqrt(sd / (v.size() - 1));
}

}  // namespace

std::vector<ReportRow> collect_report(const fs::path& folder) {
  std::map<std::pair<std::string, std::string>, Samples> groups;
  if (!fs::is_directory(folder)) throw Error("no batch folder " + folder.string());
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name != "result.json" && name != "status.json") continue;
    std::ifstream in(entry.path());
    json j;
    try {
      j = json::parse(in);
    } catch (const std::exception&) {
      continue;  // not ours or not complete: atomic writes make this rare
    }
    if (name == "status.json") {
      if (fs::exists(entry.path().parent_path() / "result.json")) continue;  // a later rerun succeeded
      groups[{j.value("task", ""), fs::path(j.value("pipeline", "")).stem().string()}].failed++;
      continue;
    }
    Samples& s = groups[{j["unit"]["task"].get<std::string>(), j["unit"]["pipeline"].get<std::string>()}];
    if (!learning_error(j).empty()) {
      s.failed++;  // its planner's episodes are there, its result (the policy's) is not
      continue;
    }
    const json& l = j.contains("learning") ? j["learning"] : json();
    if (l.is_object() && !l["curve"].empty()) {
      const json& last = l["curve"].back();
      s.success.push_back(last["success_rate"]);
      s.length.push_back(last["mean_length"]);
      s.ret.push_back(last["mean_return"]);
    } else {
      s.success.push_back(j["summary"]["success_rate"]);
      s.length.push_back(j["summary"]["mean_length"]);
      s.ret.push_back(j["summary"]["mean_return"]);
    }
    // LLM exchanges: the first program's, then the replanner's over the episodes.
    s.llm_calls += j["program"].value("llm_calls", 0) + j["summary"].value("replan_llm_calls", 0);
    s.cache_hits += j["program"].value("cache_hits", 0) + j["summary"].value("replan_cache_hits", 0);
    s.replans += j["summary"].value("replans", 0);
    s.wall_s += j.value("wall_s", 0.0);
  }
  std::vector<ReportRow> rows;
  for (const auto& [key, s] : groups) {
    ReportRow r;
    r.task = key.first;
    r.pipeline = key.second;
    r.units = static_cast<int>(s.success.size());
    r.failed_units = s.failed;
    mean_std(s.success, r.success_mean, r.success_std);
    mean_std(s.length, r.length_mean, r.length_std);
    mean_std(s.ret, r.return_mean, r.return_std);
    r.llm_calls = s.llm_calls;
    r.cache_hits = s.cache_hits;
    r.replans = s.replans;
    r.wall_s = s.wall_s;
    rows.push_back(r);
  }
  return rows;
}

std::string write_report(const fs::path& folder, const std::vector<ReportRow>& rows) {
  std::ostringstream md, csv;
  md.setf(std::ios::fixed);
  md << "| task | pipeline | seeds | success | mean length | mean return | LLM calls | cache hits | replans | wall time |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|\n";
  csv << "task,pipeline,seeds,failed_units,success_mean,success_std,length_mean,length_std,return_mean,"
         "return_std,llm_calls,cache_hits,replans,wall_s\n";
  for (const auto& r : rows) {
    md.precision(1);
    md << "| " << r.task << " | " << r.pipeline << " | " << r.units;
    if (r.failed_units) md << " (+" << r.failed_units << " failed)";
    md << " | " << 100 * r.success_mean << " ± " << 100 * r.success_std << " % | " << r.length_mean << " ± "
       << r.length_std << " | ";
    md.precision(2);
    md << r.return_mean << " ± " << r.return_std << " | " << r.llm_calls << " | " << r.cache_hits << " | "
       << r.replans << " | ";
    md.precision(1);
    md << r.wall_s << " s |\n";
    csv.precision(17);
    csv << r.task << "," << r.pipeline << "," << r.units << "," << r.failed_units << "," << r.success_mean << ","
        << r.success_std << "," << r.length_mean << "," << r.length_std << "," << r.return_mean << ","
        << r.return_std << "," << r.llm_calls << "," << r.cache_hits << "," << r.replans << "," << r.wall_s
        << "\n";
  }
  // Mean over tasks (each task's mean over seeds weighs the same), per family and over all.
  std::map<std::pair<std::string, std::string>, std::vector<const ReportRow*>> by_family;
  for (const auto& r : rows) {
    by_family[{r.task.substr(0, r.task.find('/')), r.pipeline}].push_back(&r);
    by_family[{"all", r.pipeline}].push_back(&r);
  }
  md << "\n| family | pipeline | tasks | success, mean over tasks | mean length, mean over tasks |\n";
  md << "|---|---|---|---|---|\n";
  for (const auto& [key, group] : by_family) {
    double success = 0, length = 0;
    for (const ReportRow* r : group) {
      success += r->success_mean;
      length += r->length_mean;
    }
    const double n = static_cast<double>(group.size());
    md.precision(1);
    md << "| " << key.first << " | " << key.second << " | " << group.size() << " | " << 100 * success / n << " % | "
       << length / n << " |\n";
  }
  write_file_atomically(folder / "report.md", md.str());
  write_file_atomically(folder / "report.csv", csv.str());
  return md.str();
}

}  // namespace lwm
