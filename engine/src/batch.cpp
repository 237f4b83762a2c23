#include <lwm/batch.hpp>

#include <lwm/task.hpp>

#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace lwm {

fs::path Unit::folder() const {
  std::string t = task;
  std::replace(t.begin(), t.end(), '/', '-');
  std::string p = fs::path(pipeline).stem().string();
  return fs::path(t) / p / ("seed-" + std::to_string(seed));
}

namespace {

std::uint64_t parse_seed(const std::string& file, int line, const std::string& key, const std::string& v) {
  std::uint64_t out = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || p != v.data() + v.size())
    throw ConfigError(file, line, key, "'" + v + "' is not a non-negative integer");
  return out;
}

/// Most seeds an experiment's <seeds first count> may give.
constexpr std::uint64_t kMaxSeeds = 1000000;

const char* attr(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v != nullptr ? v : "";
}

}  // namespace

Experiment load_experiment(const fs::path& file) {
  const std::string path = file.string();
  if (!fs::exists(file)) throw ConfigError(path, 0, "file", "does not exist");
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw ConfigError(path, doc.ErrorLineNum(), "xml", doc.ErrorStr() ? doc.ErrorStr() : "unreadable");
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "experiment")
    throw ConfigError(path, root ? root->GetLineNum() : 0, root ? root->Name() : "root",
                      "the root element must be <experiment>");
  Experiment e;
  e.file = path;
  e.name = root->Attribute("name") ? root->Attribute("name") : file.stem().string();
  const std::vector<std::string> elements = {"task", "pipeline", "seeds", "set", "limits", "doc"};
  for (const auto* el = root->FirstChildElement(); el; el = el->NextSiblingElement()) {
    const std::string tag = el->Name();
    const int line = el->GetLineNum();
    if (tag == "doc") continue;
    if (tag == "task") {
      const bool named = *attr(el, "name"), set = *attr(el, "set");
      if (named == set)
        throw ConfigError(path, line, named ? "task.set" : "task.name",
                          "<task> needs one of name=\"family/task\" and set=\"family/set\"");
      e.tasks.push_back({attr(el, set ? "set" : "name"), set, line});
    } else if (tag == "pipeline") {
      if (!*attr(el, "name")) throw ConfigError(path, line, "pipeline.name", "<pipeline> needs name=\"...\"");
      e.pipelines.push_back(attr(el, "name"));
    } else if (tag == "seeds") {
      if (*attr(el, "list")) {
        std::istringstream in(attr(el, "list"));
        for (std::string s; in >> s;) e.seeds.push_back(parse_seed(path, line, "seeds.list", s));
      } else {
        const std::uint64_t first = parse_seed(path, line, "seeds.first", *attr(el, "first") ? attr(el, "first") : "0");
        const std::uint64_t count = parse_seed(path, line, "seeds.count", attr(el, "count"));
        // Bounded: a count of 2^64 - 1 ran out of memory pushing seeds (tests/engine/pipeline_test.cpp).
        if (count > kMaxSeeds)
          throw ConfigError(path, line, "seeds.count", "'" + std::to_string(count) +
                                                           "' seeds: at most " + std::to_string(kMaxSeeds));
        if (count > 0 && first > UINT64_MAX - (count - 1))
          throw ConfigError(path, line, "seeds.count", "seeds " + std::to_string(first) + " ... run past " +
                                                           std::to_string(UINT64_MAX));
        for (std::uint64_t i = 0; i < count; ++i) e.seeds.push_back(first + i);
      }
    } else if (tag == "set") {
      if (!*attr(el, "key")) throw ConfigError(path, line, "set.key", "<set> needs key=\"SLOT.PARAM\" and value");
      ExperimentSet s{std::string(attr(el, "key")) + "=" + attr(el, "value"), {}, {}, line};
      std::istringstream in(attr(el, "pipeline"));
      for (std::string p; in >> p;) s.pipelines.push_back(p);
      std::istringstream tasks(attr(el, "task"));
      for (std::string t; tasks >> t;) s.tasks.push_back(t);
      e.sets.push_back(std::move(s));
    } else if (tag == "limits") {
      // The whole value, a finite number >= 0 (std::stod alone took "-5", "nan" and "5 min").
      const std::string v = attr(el, "unit_timeout_s");
      double seconds = -1;
      try {
        std::size_t used = 0;
        seconds = std::stod(v, &used);
        if (used != v.size()) seconds = -1;
      } catch (const std::exception&) {
      }
      if (!(seconds >= 0) || !std::isfinite(seconds))
        throw ConfigError(path, line, "limits.unit_timeout_s",
                          "'" + v + "' is not a number of seconds >= 0 (0: no limit)");
      e.unit_timeout_s = seconds;
    } else {
      std::string hint = closest_name(tag, elements);
      throw ConfigError(path, line, tag, "unknown element" + (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
    }
  }
  if (e.tasks.empty()) throw ConfigError(path, 0, "task", "an experiment needs at least one <task>");
  if (e.pipelines.empty()) throw ConfigError(path, 0, "pipeline", "an experiment needs at least one <pipeline>");
  if (e.seeds.empty()) e.seeds.push_back(0);
  for (const auto& s : e.sets)
    for (const auto& p : s.pipelines)
      if (std::find(e.pipelines.begin(), e.pipelines.end(), p) == e.pipelines.end()) {
        const std::string hint = closest_name(p, e.pipelines);
        throw ConfigError(path, s.line, "set.pipeline",
                          "'" + p + "' is not one of the experiment's pipelines" +
                              (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
      }
  return e;
}

std::vector<std::string> Experiment::sets_for(const std::string& task, const std::string& pipeline) const {
  auto in = [](const std::vector<std::string>& scope, const std::string& name) {
    return scope.empty() || std::find(scope.begin(), scope.end(), name) != scope.end();
  };
  std::vector<std::string> out;
  for (const auto& s : sets)
    if (in(s.pipelines, pipeline) && in(s.tasks, task)) out.push_back(s.assignment);
  return out;
}

namespace {

/// The task set `selector` names ("family/set", or a set's name alone when one family has it)
/// among every family's `sets`; a ConfigError naming the file and line otherwise.
const std::pair<std::string, TaskSet>& find_task_set(
    const Experiment& e, const TaskSelector& selector,
    const std::vector<std::pair<std::string, TaskSet>>& sets) {
  std::vector<std::string> known;
  const std::pair<std::string, TaskSet>* found = nullptr;
  for (const auto& fs : sets) {
    const std::string full = fs.first + "/" + fs.second.name;
    known.push_back(full);
    if (selector.name != full && selector.name != fs.second.name) continue;
    if (found != nullptr)
      throw ConfigError(e.file, selector.line, "task.set",
                        "'" + selector.name + "' names a set of two families; write '" + full +
                            "' or '" + found->first + "/" + found->second.name + "'");
    found = &fs;
  }
  if (found != nullptr) return *found;
  // A bare name is compared with the sets' bare names; the hint is given in full.
  std::vector<std::string> names = known;
  if (selector.name.find('/') == std::string::npos)
    for (std::size_t i = 0; i < sets.size(); ++i) names[i] = sets[i].second.name;
  const std::string closest = closest_name(selector.name, names);
  const auto match = closest.empty() ? names.end() : std::find(names.begin(), names.end(), closest);
  const std::string hint = match == names.end() ? "" : known[match - names.begin()];
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw ConfigError(e.file, selector.line, "task.set",
                    "no family has the task set '" + selector.name + "'" +
                        (hint.empty() ? "" : "; did you mean '" + hint + "'?") + "; known: " +
                        (list.empty() ? "none" : list));
}

}  // namespace

std::vector<Unit> expand_units(const Experiment& e, const PluginHost& host) {
  std::vector<std::string> all;  // every "family/task" the build has
  std::vector<std::pair<std::string, TaskSet>> sets;  // every family's task sets, by family
  for (const auto& family : host.names("family")) {
    auto f = const_cast<PluginHost&>(host).create<TaskFamily>("family", family);
    for (const auto& t : f->task_names()) all.push_back(family + "/" + t);
    for (auto& s : f->task_sets()) sets.emplace_back(family, std::move(s));
  }
  std::vector<std::string> tasks;
  auto add = [&tasks](const std::string& name) {
    if (std::find(tasks.begin(), tasks.end(), name) == tasks.end()) tasks.push_back(name);
  };
  auto matches = [](const std::string& pattern, const std::string& name) {
    auto split = [](const std::string& s) {
      auto k = s.find('/');
      return std::pair{s.substr(0, k), k == std::string::npos ? std::string() : s.substr(k + 1)};
    };
    auto [pf, pt] = split(pattern);
    auto [nf, nt] = split(name);
    return (pf == "*" || pf == nf) && (pt == "*" || pt == nt);
  };
  for (const auto& selector : e.tasks) {
    if (selector.set) {
      const auto& [family, set] = find_task_set(e, selector, sets);
      for (const auto& t : set.tasks) add(family + "/" + t);
      continue;
    }
    bool matched = false;
    for (const auto& name : all) {
      if (!matches(selector.name, name)) continue;
      matched = true;
      add(name);
    }
    if (!matched) {
      std::string hint = closest_name(selector.name, all);
      throw Error(e.file + ": task pattern '" + selector.name + "' matches no task" +
                  (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
    }
  }
  for (const auto& s : e.sets)
    for (const auto& t : s.tasks)
      if (std::find(tasks.begin(), tasks.end(), t) == tasks.end()) {
        const std::string hint = closest_name(t, tasks);
        throw ConfigError(e.file, s.line, "set.task",
                          "'" + t + "' is not one of the experiment's tasks" +
                              (hint.empty() ? "" : "; did you mean '" + hint + "'?"));
      }
  std::vector<Unit> units;
  for (const auto& t : tasks)
    for (const auto& p : e.pipelines)
      for (auto s : e.seeds) {
        Unit u;
        u.index = static_cast<int>(units.size());
        u.task = t;
        u.pipeline = p;
        u.seed = s;
        units.push_back(u);
      }
  return units;
}

std::pair<int, int> parse_shard(const std::string& text) {
  int k = -1, n = 0;
  auto slash = text.find('/');
  auto num = [](const std::string& s, int& out) {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && p == s.data() + s.size();
  };
  if (slash == std::string::npos || !num(text.substr(0, slash), k) || !num(text.substr(slash + 1), n) ||
      n < 1 || k < 0 || k >= n)
    throw Error("--shard '" + text + "': expected K/N with 0 <= K < N, e.g. 0/4");
  return {k, n};
}

std::vector<Unit> shard_units(const std::vector<Unit>& units, int k, int n) {
  std::vector<Unit> out;
  for (const auto& u : units)
    if (u.index % n == k) out.push_back(u);
  return out;
}

std::string learning_error(const nlohmann::json& result) {
  if (!result.contains("learning") || result["learning"].value("ok", true)) return "";
  const std::string e = result["learning"].value("error", "");
  const std::string first = e.substr(0, e.find('\n'));
  return first.empty() ? "the learner failed" : first;
}

bool unit_complete(const fs::path& folder) {
  std::ifstream in(folder / "result.json");
  if (!in) return false;
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    return j.value("format", "") == "lwm-result-1" && j.contains("summary") && learning_error(j).empty();
  } catch (const std::exception&) {
    return false;
  }
}

std::string learning_error(const fs::path& folder) {
  std::ifstream in(folder / "result.json");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? "" : learning_error(j);
}

nlohmann::json unit_identity(const Experiment& e, const Unit& u) {
  return {{"format", "lwm-unit-1"}, {"experiment", e.name}, {"task", u.task},
          {"pipeline", u.pipeline}, {"seed", u.seed}, {"sets", e.sets_for(u.task, u.pipeline)}};
}

namespace {

nlohmann::json read_json_or_null(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? nlohmann::json() : j;
}

std::string describe_unit(const nlohmann::json& id) {
  std::string sets;
  for (const auto& s : id.value("sets", nlohmann::json::array())) sets += " --set " + s.get<std::string>();
  return "experiment '" + id.value("experiment", std::string("?")) + "': " + id.value("task", std::string("?")) +
         " " + id.value("pipeline", std::string("?")) + " seed " +
         std::to_string(id.value("seed", std::uint64_t{0})) + sets;
}

}  // namespace

void check_batch_folder(const Experiment& e, const std::vector<Unit>& units, const fs::path& out) {
  std::error_code ec;
  if (!fs::is_directory(out, ec)) return;
  const std::string fix = "give this experiment another --out, or remove what is there";
  const nlohmann::json batch = read_json_or_null(out / "batch.json");
  if (batch.is_object() && batch.value("experiment", std::string()) != e.name)
    throw Error(out.string() + " holds the batch of experiment '" + batch.value("experiment", std::string("?")) +
                "' (" + (out / "batch.json").string() + "), not of '" + e.name + "': " + fix);
  std::vector<std::string> problems;
  // Units of another experiment anywhere below (<task>/<pipeline>/seed-<s>/unit.json).
  for (auto it = fs::recursive_directory_iterator(out, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it.depth() >= 3) it.disable_recursion_pending();
    if (it->path().filename() != "unit.json") continue;
    const nlohmann::json id = read_json_or_null(it->path());
    if (id.is_object() && id.value("experiment", std::string()) != e.name)
      problems.push_back(it->path().parent_path().string() + " holds a unit of " + describe_unit(id));
  }
  // This experiment's unit folders: the same unit with the same overrides, or nothing yet.
  for (const auto& u : units) {
    const fs::path dir = out / u.folder();
    const nlohmann::json want = unit_identity(e, u);
    const nlohmann::json id = read_json_or_null(dir / "unit.json");
    if (id.is_object()) {
      if (id.value("experiment", std::string()) == e.name && id != want)
        problems.push_back(dir.string() + " holds " + describe_unit(id) + "; this experiment runs " +
                           describe_unit(want));
      continue;
    }
    const nlohmann::json result = read_json_or_null(dir / "result.json");  // a folder from before unit.json
    if (result.is_object() && result.contains("unit") &&
        (result["unit"].value("task", std::string()) != u.task ||
         result["unit"].value("seed", std::uint64_t{0}) != u.seed))
      problems.push_back(dir.string() + " holds the result of " + result["unit"].value("task", std::string("?")) +
                         " seed " + std::to_string(result["unit"].value("seed", std::uint64_t{0})));
  }
  if (problems.empty()) return;
  std::string msg = out.string() + " holds units that are not this experiment's ('" + e.name + "'): " + fix + ":";
  for (std::size_t i = 0; i < problems.size() && i < 5; ++i) msg += "\n  " + problems[i];
  if (problems.size() > 5) msg += "\n  ... and " + std::to_string(problems.size() - 5) + " more";
  throw Error(msg);
}

}  // namespace lwm
