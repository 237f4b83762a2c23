#include <lwm/kinds.hpp>
#include <lwm/pipeline.hpp>

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <charconv>
#include <sstream>

namespace fs = std::filesystem;

namespace lwm {

const std::vector<std::string>& stage_slots() {
  static const std::vector<std::string> slots = kind_names([](const KindInfo& k) { return k.stage; });
  return slots;
}

const std::vector<std::string>& required_stage_slots() {
  static const std::vector<std::string> slots = kind_names([](const KindInfo& k) { return k.planner; });
  return slots;
}

namespace {

const std::vector<std::string> kRunKeys = {"episodes",          "seed",          "budget",
                                           "terminate_on_success", "advance_tolerance",
                                           "substate_steps",   "gripper_steps",     "gripper_still",
                                           "max_replans"};

/// "; <file>: <why>" when the host refused a library named like the plugin asked for (e.g. one
/// built against another plugin ABI), so that the error says why it is not there; else "".
std::string refused_library(const PluginHost& host, const std::string& kind, const std::string& name) {
  try {
    host.find(kind, name);
  } catch (const PluginLoadError& e) {
    if (e.details.loader_message.find("lwm_" + kind + "_" + name + ".so") != std::string::npos)
      return "; " + e.details.loader_message;
  }
  return "";
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  std::string c = closest_name(word, candidates);
  std::string out = c.empty() ? "" : "; did you mean '" + c + "'?";
  out += " (valid:";
  for (const auto& n : candidates) out += " " + n;
  return out + ")";
}

/// "no <what> '<name>'; did you mean ...? (valid: a b; searched: /dir ...)", with "none is
/// installed" for an empty list, and why the host refused a library of that name if it did.
std::string missing_plugin(const PluginHost& host, const std::string& kind, const std::string& what,
                           const std::string& name) {
  const std::vector<std::string> names = host.names(kind);
  const std::string c = closest_name(name, names);
  std::string out = "no " + what + " '" + name + "'" + (c.empty() ? "" : "; did you mean '" + c + "'?");
  out += names.empty() ? " (none is installed;" : " (valid:";
  for (const auto& n : names) out += " " + n;
  if (!names.empty()) out += ";";
  out += " searched:";
  for (const auto& dir : host.search_path()) out += " " + dir.string();
  return out + ")" + refused_library(host, kind, name);
}

/// The elements a pipeline file may hold: one per kind (kinds.hpp), <run> and <doc>.
std::vector<std::string> element_names() {
  std::vector<std::string> names;
  for (const KindInfo& k : kKinds) names.emplace_back(k.element);
  names.insert(names.begin() + 1, {"run", "doc"});
  return names;
}

const std::string kTaskElement(kind_info(PluginKind::family).element);

}  // namespace

std::map<std::string, std::string> PipelineConfig::values(const std::string& slot) const {
  std::map<std::string, std::string> out;
  auto it = stages.find(slot);
  if (it != stages.end())
    for (const auto& [k, s] : it->second.params) out[k] = s.value;
  return out;
}

PipelineConfig load_pipeline(const fs::path& file) {
  const std::string path = file.string();
  tinyxml2::XMLDocument doc;
  if (!fs::exists(file)) throw ConfigError(path, 0, "file", "does not exist");
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw ConfigError(path, doc.ErrorLineNum(), "xml", doc.ErrorStr() ? doc.ErrorStr() : "unreadable");
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "pipeline")
    throw ConfigError(path, root ? root->GetLineNum() : 0, root ? root->Name() : "root",
                      "the root element must be <pipeline>");
  PipelineConfig c;
  c.file = path;
  c.name = root->Attribute("name") ? root->Attribute("name") : file.stem().string();
  for (const tinyxml2::XMLAttribute* a = root->FirstAttribute(); a; a = a->Next())
    if (std::string(a->Name()) != "name")
      throw ConfigError(path, root->GetLineNum(), a->Name(),
                        "unknown attribute of <pipeline>" + suggestion(a->Name(), {"name"}));

  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    const int line = e->GetLineNum();
    auto attrs = [&](auto&& fn) {
      for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
        fn(std::string(a->Name()), Setting{a->Value(), line, path});
    };
    if (tag == "doc") continue;
    if (tag == kTaskElement) {
      attrs([&](const std::string& k, const Setting& s) {
        if (k == "name") c.task = s; else c.task_options[k] = s;
      });
      if (c.task.value.empty()) throw ConfigError(path, line, "task", "<task> needs name=\"family/task\"");
      continue;
    }
    if (tag == "run") {
      attrs([&](const std::string& k, const Setting& s) { c.run[k] = s; });
      continue;
    }
    const KindInfo* kind = find_kind_by_element(tag);
    if (kind == nullptr || !kind->stage)
      throw ConfigError(path, line, tag, "unknown element" + suggestion(tag, element_names()));
    const std::string slot(kind->name);
    if (c.stages.count(slot))
      throw ConfigError(path, line, tag, "slot given twice (first at line " +
                                             std::to_string(c.stages[slot].where.line) + ")");
    StageConfig st;
    attrs([&](const std::string& k, const Setting& s) {
      if (k == "plugin") { st.plugin = s.value; st.where = s; } else st.params[k] = s;
    });
    if (st.plugin.empty()) throw ConfigError(path, line, slot + ".plugin", "missing plugin=\"NAME\"");
    c.stages[slot] = std::move(st);
  }
  return c;
}

void apply_overrides(PipelineConfig& c, const std::vector<std::string>& stage_overrides,
                     const std::vector<std::string>& set_overrides) {
  for (const auto& o : stage_overrides) {
    auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == o.size())
      throw ConfigError("--stage", 0, o, "expected SLOT=PLUGIN");
    const std::string slot = o.substr(0, eq), plugin = o.substr(eq + 1);
    const auto& slots = stage_slots();
    if (std::find(slots.begin(), slots.end(), slot) == slots.end())
      throw ConfigError("--stage", 0, slot, "unknown stage slot" + suggestion(slot, slots));
    StageConfig& st = c.stages[slot];
    if (st.plugin != plugin) st.params.clear();  // parameters belonged to the replaced plugin
    st.plugin = plugin;
    st.where = Setting{plugin, 0, "--stage"};
  }
  for (const auto& o : set_overrides) {
    auto eq = o.find('=');
    auto dot = o.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
      throw ConfigError("--set", 0, o, "expected SLOT.PARAM=VALUE (SLOT may be run or task)");
    const std::string slot = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1);
    Setting s{o.substr(eq + 1), 0, "--set"};
    if (slot == "run") {
      c.run[key] = s;
    } else if (slot == "task") {
      if (key == "name") c.task = s; else c.task_options[key] = s;
    } else {
      auto it = c.stages.find(slot);
      if (it == c.stages.end()) {
        std::vector<std::string> present = {"run", "task"};
        for (const auto& [k, v] : c.stages) present.push_back(k);
        throw ConfigError("--set", 0, slot, "no such stage in this pipeline" + suggestion(slot, present));
      }
      it->second.params[key] = s;
    }
  }
}

namespace {

template <class T>
T parse_run_number(const std::string& key, const Setting& s) {
  T out{};
  auto [p, ec] = std::from_chars(s.value.data(), s.value.data() + s.value.size(), out);
  if (ec != std::errc() || p != s.value.data() + s.value.size())
    throw ConfigError(s.origin, s.line, "run." + key, "'" + s.value + "' is not a valid number");
  return out;
}

}  // namespace

RunConfig run_config_of(const PipelineConfig& c) {
  const std::string file = c.file.empty() ? "<pipeline>" : c.file;
  RunConfig r;
  for (const auto& [key, s] : c.run) {
    if (std::find(kRunKeys.begin(), kRunKeys.end(), key) == kRunKeys.end())
      throw ConfigError(s.origin, s.line, "run." + key, "unknown run parameter" + suggestion(key, kRunKeys));
    if (key == "episodes") r.episodes = parse_run_number<int>(key, s);
    else if (key == "seed") r.seed = parse_run_number<std::uint64_t>(key, s);
    else if (key == "budget") r.budget = parse_run_number<long>(key, s);
    else if (key == "substate_steps") r.substate_steps = parse_run_number<int>(key, s);
    else if (key == "gripper_steps") r.gripper_steps = parse_run_number<int>(key, s);
    else if (key == "max_replans") r.max_replans = parse_run_number<int>(key, s);
    else if (key == "advance_tolerance" || key == "gripper_still") {
      double& v = key == "advance_tolerance" ? r.advance_tolerance : r.gripper_still;
      try {
        std::size_t used = 0;
        v = std::stod(s.value, &used);
        if (used != s.value.size() || !(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw ConfigError(s.origin, s.line, "run." + key, "'" + s.value + "' is not a number >= 0");
      }
    } else if (key == "terminate_on_success") {
      if (s.value == "true" || s.value == "1") r.terminate_on_success = true;
      else if (s.value == "false" || s.value == "0") r.terminate_on_success = false;
      else throw ConfigError(s.origin, s.line, "run." + key, "'" + s.value + "' is not true/false");
    }
  }
  // A value out of range names where it was set (the file's line, or --set).
  auto at_least = [&](const char* key, long value, long lo) {
    if (value >= lo) return;
    auto it = c.run.find(key);
    const std::string origin = it == c.run.end() || it->second.origin.empty() ? file : it->second.origin;
    throw ConfigError(origin, it == c.run.end() ? 0 : it->second.line, std::string("run.") + key,
                      "'" + std::to_string(value) + "' is out of range: must be at least " + std::to_string(lo));
  };
  at_least("episodes", r.episodes, 1);
  at_least("budget", r.budget, 0);
  at_least("substate_steps", r.substate_steps, 1);
  at_least("gripper_steps", r.gripper_steps, 1);
  at_least("max_replans", r.max_replans, 0);
  return r;
}

void validate_pipeline(PipelineConfig& c, const PluginHost& host) {
  const std::string file = c.file.empty() ? "<pipeline>" : c.file;
  // The planner's four slots come together; a pipeline has the planner, a learner, or both.
  const bool any_planner = std::any_of(required_stage_slots().begin(), required_stage_slots().end(),
                                       [&](const std::string& s) { return c.stages.count(s) != 0; });
  if (any_planner || !c.stages.count("learner"))
    for (const auto& slot : required_stage_slots())
      if (!c.stages.count(slot))
        throw ConfigError(file, 0, slot, "the pipeline has no <" + slot + "> stage; the planner needs "
                                         "world_model, codespace, upsample and action (or use a learner alone)");
  for (auto& [slot, st] : c.stages) {
    const std::string origin = st.where.origin.empty() ? file : st.where.origin;
    const std::vector<std::string> names = host.names(slot);
    if (std::find(names.begin(), names.end(), st.plugin) == names.end())
      throw ConfigError(origin, st.where.line, slot + ".plugin",
                        missing_plugin(host, slot, slot + " plugin named", st.plugin));
    const PluginInfo& info = host.find(slot, st.plugin);
    for (const auto& [key, s] : st.params) {
      try {
        PluginHost::validate(info, {{key, s.value}});
      } catch (const Error& e) {
        throw ConfigError(s.origin.empty() ? file : s.origin, s.line, slot + "." + key, e.what());
      }
    }
  }
  if (!c.task.value.empty()) {
    const std::string& t = c.task.value;
    const std::string origin = c.task.origin.empty() ? file : c.task.origin;
    auto slash = t.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == t.size())
      throw ConfigError(origin, c.task.line, "task.name", "'" + t + "' is not of the form family/task");
    const std::string family = t.substr(0, slash);
    const std::vector<std::string> families = host.names("family");
    if (std::find(families.begin(), families.end(), family) == families.end())
      throw ConfigError(origin, c.task.line, "task.name", missing_plugin(host, "family", "task family", family));
    const PluginInfo& info = host.find("family", family);
    for (const auto& [key, s] : c.task_options) {
      try {
        PluginHost::validate(info, {{key, s.value}});
      } catch (const Error& e) {
        throw ConfigError(s.origin.empty() ? file : s.origin, s.line, "task." + key, e.what());
      }
    }
  }
  const RunConfig r = run_config_of(c);
  auto where = [&](const std::string& slot) -> const Setting& { return c.stages.at(slot).where; };
  if (c.stages.count("replan") && !c.stages.count("feedback"))
    throw ConfigError(where("replan").origin.empty() ? file : where("replan").origin, where("replan").line,
                      "replan", "a <replan> stage acts on feedback: the pipeline needs a <feedback> stage too");
  if (c.stages.count("feedback") && !c.stages.count("world_model"))
    throw ConfigError(where("feedback").origin.empty() ? file : where("feedback").origin,
                      where("feedback").line, "feedback",
                      "a <feedback> stage watches the planner's episodes: the pipeline needs the planner");
  c.run_config = r;
}

std::string effective_pipeline_xml(const PipelineConfig& c, const PluginHost& host) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  auto* root = doc.NewElement("pipeline");
  root->SetAttribute("name", c.name.c_str());
  doc.InsertEndChild(root);
  auto* note = doc.NewElement("doc");
  note->SetText(("effective configuration" + (c.file.empty() ? "" : " of " + c.file) +
                 ", with command-line overrides and every default").c_str());
  root->InsertEndChild(note);
  if (!c.task.value.empty()) {
    auto* t = doc.NewElement(kTaskElement.c_str());
    t->SetAttribute("name", c.task.value.c_str());
    for (const auto& [k, s] : c.task_options) t->SetAttribute(k.c_str(), s.value.c_str());
    root->InsertEndChild(t);
  }
  auto* run = doc.NewElement("run");
  const RunConfig& r = c.run_config;
  run->SetAttribute("episodes", r.episodes);
  run->SetAttribute("seed", std::to_string(r.seed).c_str());
  run->SetAttribute("budget", std::to_string(r.budget).c_str());
  run->SetAttribute("terminate_on_success", r.terminate_on_success ? "true" : "false");
  char tol[32];
  *std::to_chars(tol, tol + sizeof tol - 1, r.advance_tolerance).ptr = '\0';  // shortest exact form
  run->SetAttribute("advance_tolerance", tol);
  run->SetAttribute("substate_steps", r.substate_steps);
  run->SetAttribute("gripper_steps", r.gripper_steps);
  run->SetAttribute("gripper_still", r.gripper_still);
  run->SetAttribute("max_replans", r.max_replans);
  root->InsertEndChild(run);
  for (const auto& slot : stage_slots()) {
    auto it = c.stages.find(slot);
    if (it == c.stages.end()) continue;
    auto* e = doc.NewElement(std::string(find_kind(slot)->element).c_str());
    e->SetAttribute("plugin", it->second.plugin.c_str());
    Params p = PluginHost::validate(host.find(slot, it->second.plugin), c.values(slot));
    for (const auto& [k, v] : p.values()) e->SetAttribute(k.c_str(), v.c_str());
    root->InsertEndChild(e);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace lwm
