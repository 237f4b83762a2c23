#include "prompts.hpp"

#include <lwm/error.hpp>
#include <lwm/text_limits.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace lwm::openai {

namespace {

// Placeholders every template may use (filled from the TaskSpec and the example state).
const std::set<std::string> kTaskKeys = {
    "task", "description", "description_detailed", "state_space", "workspace",
    "output_format", "signature", "example_state"};

const char* const kSignature =
    "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
    "  -- init_obj:     {x, y, z}  initial position of the task object\n"
    "  -- goal:         {x, y, z}  goal position\n"
    "  -- init_ee:      {x, y, z}  initial position of the end effector (tool centre point)\n"
    "  -- init_gripper: number     initial gripper closure, 0 open .. 1 closed\n"
    "  ...\n"
    "  return waypoints\n"
    "end";

const char* const kOutputFormat =
    "A Lua list of waypoints, in the order the robot should reach them. Each waypoint is\n"
    "  { {ee_x, ee_y, ee_z}, {obj_x, obj_y, obj_z}, {goal_x, goal_y, goal_z}, gripper }\n"
    "that is: where the end effector should be, where the object should be at that moment, the "
    "goal, and the gripper closure in [0, 1] (0 open, 1 closed). Numbers must be finite and "
    "end-effector positions must lie inside the workspace. The engine interpolates between "
    "waypoints, so a few waypoints per phase of the motion are enough (at most a few hundred).";

const char* const kOutputFormatDirect =
    "A list of waypoints, in the order the robot should reach them, written out as numbers: a "
    "Lua table literal or a JSON array. Each waypoint is\n"
    "  { {ee_x, ee_y, ee_z}, {obj_x, obj_y, obj_z}, {goal_x, goal_y, goal_z}, gripper }\n"
    "(JSON: [[ee_x, ee_y, ee_z], [obj_x, obj_y, obj_z], [goal_x, goal_y, goal_z], gripper]): "
    "where the end effector should be, where the object should be at that moment, the goal, and "
    "the gripper closure in [0, 1] (0 open, 1 closed). End-effector positions must lie inside "
    "the workspace. The engine interpolates between waypoints, so a few per phase are enough.";

std::string read_template(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw Error("world_model/openai: prompt template " + file.string() +
                " cannot be read (parameter prompts names the folder)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Throws unless every {{name}} in `text` is in `allowed`.
void check_placeholders(const std::string& text, const std::set<std::string>& allowed,
                        const fs::path& file) {
  static const std::regex placeholder(R"(\{\{\s*([A-Za-z0-9_]*)\s*\}\})");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), placeholder);
       it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1].str();
    if (allowed.count(name) == 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const std::string closest =
          closest_name(name, std::vector<std::string>(allowed.begin(), allowed.end()));
      throw Error("world_model/openai: prompt template " + file.string() +
                  " uses an unknown placeholder {{" + name + "}}" +
                  (closest.empty() ? "" : "; did you mean {{" + closest + "}}?") +
                  " (valid here: " + list + ")");
    }
  }
}

/// Replaces every {{name}} by its value; collapses the blank lines an empty value leaves behind.
std::string fill(const std::string& text, const std::map<std::string, std::string>& values) {
  static const std::regex placeholder(R"(\{\{\s*([A-Za-z0-9_]*)\s*\}\})");
  std::string out;
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), placeholder);
       it != std::sregex_iterator(); ++it) {
    out.append(text, last, static_cast<std::size_t>(it->position()) - last);
    const auto v = values.find((*it)[1].str());
    if (v != values.end()) out += v->second;
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  out.append(text, last, std::string::npos);
  std::string collapsed;
  int newlines = 0;
  for (char c : out) {
    newlines = c == '\n' ? newlines + 1 : 0;
    if (newlines <= 2) collapsed += c;
  }
  while (!collapsed.empty() && (collapsed.back() == '\n' || collapsed.back() == ' '))
    collapsed.pop_back();
  return collapsed;
}

std::string num(double v, const char* format = "%.4f") {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  std::string out = buf;
  // "-0.0000" (a tiny negative number) reads as a sign error; print it as 0.
  if (out.size() > 1 && out[0] == '-' && out.find_first_not_of("0.", 1) == std::string::npos)
    out.erase(0, 1);
  return out;
}

std::string vec(const Vec3& v) {
  return "{" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "}";
}

std::string range(const Box& b, int axis) {
  return std::string(1, "xyz"[axis]) + " [" + num(b.lo[axis], "%.4g") + ", " +
         num(b.hi[axis], "%.4g") + "]";
}

std::string read_program(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

PromptVariant parse_prompt_variant(const std::string& text) {
  if (text == "terse") return PromptVariant::terse;
  if (text == "detailed") return PromptVariant::detailed;
  if (text == "direct") return PromptVariant::direct;
  throw Error("world_model/openai: prompt '" + text + "' is not one of: terse, detailed, direct");
}

std::string to_string(PromptVariant v) {
  switch (v) {
    case PromptVariant::terse: return "terse";
    case PromptVariant::detailed: return "detailed";
    case PromptVariant::direct: return "direct";
  }
  return "?";
}

std::vector<FewShot> choose_few_shot(const fs::path& programs, const TaskSpec& task, int count) {
  std::vector<FewShot> out;
  if (count <= 0) return out;
  const std::string own_base = base_task_name(task.name);
  std::vector<std::string> families;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(programs, ec))
    if (e.is_directory()) families.push_back(e.path().filename().string());
  std::sort(families.begin(), families.end());
  // The task's own family first.
  std::stable_partition(families.begin(), families.end(),
                        [&](const std::string& f) { return f == task.family; });
  for (const std::string& family : families) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(programs / family, ec))
      if (e.is_regular_file() && e.path().extension() == ".lua")
        names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    for (const std::string& name : names) {
      // Never the task's own, nor the base task's that a -dynamic variant is served.
      if (family == task.family && (name == task.name || name == own_base)) continue;
      out.push_back({family + "/" + name, read_program(programs / family / (name + ".lua"))});
      if (static_cast<int>(out.size()) == count) return out;
    }
  }
  return out;
}

Prompts::Prompts(const fs::path& dir, PromptVariant variant) : variant_(variant) {
  const bool direct = variant == PromptVariant::direct;
  const fs::path system = dir / (direct ? "system_direct.txt" : "system.txt");
  const fs::path task = dir / ("task_" + to_string(variant) + ".txt");
  const fs::path few_shot = dir / "few_shot.txt";
  const fs::path replan = dir / (direct ? "replan_direct.txt" : "replan.txt");
  system_ = read_template(system);
  task_ = read_template(task);
  replan_ = read_template(replan);
  check_placeholders(system_, kTaskKeys, system);
  std::set<std::string> task_keys = kTaskKeys;
  if (!direct) task_keys.insert("few_shot");
  check_placeholders(task_, task_keys, task);
  std::set<std::string> replan_keys = kTaskKeys;
  replan_keys.insert({"feedback", "previous_program"});
  check_placeholders(replan_, replan_keys, replan);
  if (!direct) {
    few_shot_ = read_template(few_shot);
    check_placeholders(few_shot_, {"example_task", "example_program"}, few_shot);
  }
}

Prompts::Values Prompts::task_values(const TaskSpec& task, const State& s) const {
  const bool direct = variant_ == PromptVariant::direct;
  Values v;
  v["task"] = task.full_name();
  v["description"] = task.description;
  v["description_detailed"] =
      task.description_detailed.empty() ? task.description : task.description_detailed;
  v["state_space"] = task.state_space;
  v["workspace"] = range(task.workspace, 0) + ", " + range(task.workspace, 1) + ", " +
                   range(task.workspace, 2) + " (metres)";
  v["output_format"] = direct ? kOutputFormatDirect : kOutputFormat;
  v["signature"] = kSignature;
  v["example_state"] = "init_obj = " + vec(s.obj) + "\ngoal = " + vec(s.goal) +
                       "\ninit_ee = " + vec(s.ee) + "\ninit_gripper = " + num(s.gripper);
  return v;
}

std::vector<Message> Prompts::first_turn(const TaskSpec& task, const State& example,
                                         const std::vector<FewShot>& examples) const {
  Values v = task_values(task, example);
  std::string shots;
  for (const FewShot& f : examples) {
    if (!shots.empty()) shots += "\n\n";
    std::string program = f.source;
    while (!program.empty() && (program.back() == '\n' || program.back() == ' ')) program.pop_back();
    shots += fill(few_shot_, {{"example_task", f.task}, {"example_program", program}});
  }
  v["few_shot"] = shots;
  return {{"system", fill(system_, v)}, {"user", fill(task_, v)}};
}

std::string Prompts::replan(const TaskSpec& task, const State& example,
                            const std::string& previous, const std::string& feedback) const {
  Values v = task_values(task, example);
  // Feedback quotes what a program did (its errors and prints): bounded, whatever made it.
  v["feedback"] = capped_text(feedback, 2 * kMaxFeedbackBytes);
  v["previous_program"] = previous;
  return fill(replan_, v);
}

}  // namespace lwm::openai
