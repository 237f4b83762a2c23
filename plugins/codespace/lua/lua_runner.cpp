#include "lua_runner.hpp"

#include "lua_isolation.hpp"

#include <lwm/text_limits.hpp>

#include <cstdio>

namespace lwm::lua {
namespace {

constexpr const char* kEntryPoint = "generate_trajectory";
constexpr const char* kChunkName = "program";

/// Appends what the program printed, so the world model sees its own debugging output.
std::string with_log(std::string text, const Sandbox& sandbox) {
  if (!sandbox.log().empty()) {
    text += "\nThe program printed:\n";
    text += sandbox.log();
  }
  if (sandbox.log_dropped() > 0) text += truncation_marker(sandbox.log_dropped());
  return text;
}

std::string vec_text(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "{%.4g, %.4g, %.4g}", v.x(), v.y(), v.z());
  return buf;
}

/// The arguments of a failed call, so the world model can tell which situations break it.
std::string arguments_text(const State& s) {
  char g[32];
  std::snprintf(g, sizeof g, "%.4g", s.gripper);
  std::string elements;
  if (!s.elements.empty()) {
    elements = ", {";
    for (std::size_t i = 0; i < s.elements.size(); ++i)
      elements += (i ? ", {name = '" : "{name = '") + s.elements[i].name + "', obj = " +
                  vec_text(s.elements[i].obj) + ", goal = " + vec_text(s.elements[i].goal) + "}";
    elements += "}";
  }
  return "\n(called as generate_trajectory(" + vec_text(s.obj) + ", " + vec_text(s.goal) + ", " +
         vec_text(s.ee) + ", " + g + elements + "))";
}

ChildLimits child_limits(const SandboxConfig& c, std::size_t max_waypoints, int phases) {
  ChildLimits l;
  l.phase_s = c.timeout_s + kKillGrace_s;
  l.cpu_s = phases * c.timeout_s + 2.0;
  l.extra_bytes = 2 * c.memory_bytes + (64u << 20);
  l.max_report_bytes = 64 + 2 * kMaxFeedbackBytes + max_waypoints * 10 * sizeof(double);
  return l;
}

/// Which part of the program's code a child was running.
enum class Part { top_level, call };

/// Feedback for a child that did not report: killed at its deadline, died, or never started.
std::string unreported(const ChildRun& run, Part part, const SandboxConfig& config) {
  const char* who = part == Part::call ? "generate_trajectory was stopped: "
                                       : "the program's top-level code was stopped: ";
  switch (run.end) {
    case ChildEnd::deadline:
      return who + limit_text(Limit::time, config) +
             " [the code space killed the process running it: it was inside one operation that "
             "the time checks cannot interrupt, such as a library call walking a long chain of "
             "__index or __newindex metatables]";
    case ChildEnd::died:
      return who + std::string("the process running it ended without an answer (") + run.detail +
             ")";
    case ChildEnd::bad_report:
    case ChildEnd::not_started:
    case ChildEnd::reported:
      break;
  }
  return "internal error in codespace/lua: the process running the program failed: " + run.detail;
}

/// Runs `body` in a child and turns what came back into a CallResult (never ok unless the child
/// reported ok). `part_of` says which part was running when the child stopped reporting.
template <typename Body>
CallResult isolated(const SandboxConfig& config, int phases, std::size_t max_waypoints, Body body,
                    Part (*part_of)(int phases_done), const std::string& suffix) {
  const ChildRun run = run_in_child(child_limits(config, max_waypoints, phases), [&](ChildChannel& channel) {
    CallResult r = body(channel);
    cap_text(r.feedback, kMaxFeedbackBytes);
    channel.report(encode_call_result(r));
  });
  CallResult result;
  if (run.end == ChildEnd::reported && decode_call_result(run.report, max_waypoints, result)) {
    cap_text(result.feedback, kMaxFeedbackBytes);
    if (result.ok) result.feedback.clear();
    else result.waypoints.clear();
    return result;
  }
  result = CallResult{};
  if (run.end == ChildEnd::reported) {
    result.feedback = "internal error in codespace/lua: the program's process sent a malformed "
                      "answer";
  } else {
    result.feedback = unreported(run, part_of(run.phases_done), config) + suffix;
  }
  cap_text(result.feedback, kMaxFeedbackBytes);
  return result;
}

/// In a child: the top-level code of the loaded program, then the lookup of the entry point.
CallResult check_top_level(Sandbox& sandbox) {
  CallResult result;
  const RunOutcome run = sandbox.run_loaded();
  if (!run.ok()) {
    result.feedback = with_log(std::string(run.kind == RunOutcome::Kind::limit
                                               ? "the program's top-level code was stopped: "
                                               : "the program's top-level code raised an error: ") +
                                   run.message,
                               sandbox);
    return result;
  }
  const std::string found = sandbox.bind_function(kEntryPoint);
  if (!found.empty()) {
    result.feedback = std::string("the program does not define a global function ") +
                      kEntryPoint + "(init_obj, goal, init_ee, init_gripper) (" + kEntryPoint +
                      " is " + found +
                      "); define it at the top level as `function " + kEntryPoint +
                      "(init_obj, goal, init_ee, init_gripper) ... end`, not as a local";
    return result;
  }
  result.ok = true;
  return result;
}

}  // namespace

CallResult compile_program(const std::string& source, const SandboxConfig& config,
                           const TrajectoryRules& rules, std::unique_ptr<LoadedProgram>& out) {
  out.reset();
  CallResult result;
  std::string why;
  std::unique_ptr<Sandbox> sandbox = Sandbox::open(config, &why);
  if (!sandbox) {
    result.feedback = "the Lua sandbox could not start: " + why;
    return result;
  }
  // Parsing runs no program code, so it happens here; the top-level code runs in a child.
  const RunOutcome load = sandbox->load_chunk(source, kChunkName);
  if (!load.ok()) {
    result.feedback = (load.kind == RunOutcome::Kind::syntax
                           ? "the program does not compile: "
                           : "the program's text could not be loaded: ") +
                      load.message;
    if (load.kind == RunOutcome::Kind::syntax && source.find("```") != std::string::npos)
      result.feedback += " (the text contains ``` markdown fences: send only the Lua code)";
    return result;
  }
  Sandbox& loaded = *sandbox;
  result = isolated(
      config, 1, 0, [&](ChildChannel&) { return check_top_level(loaded); },
      [](int) { return Part::top_level; }, "");
  if (result.ok) out.reset(new LoadedProgram{std::move(sandbox), config, rules});
  return result;
}

namespace {

// In a child: the top-level code again (phase 1), then generate_trajectory (phase 2).
CallResult call_in_child(LoadedProgram& p, const State& initial, ChildChannel& channel) {
  Sandbox& sandbox = *p.sandbox;
  CallResult result = check_top_level(sandbox);
  if (!result.ok) {
    result.feedback += " (the top-level code runs again, from the compiled program, before "
                       "each call)" + arguments_text(initial);
    return result;
  }
  channel.next_phase();
  result = CallResult{};
  const RunOutcome run = sandbox.call(initial);
  if (!run.ok()) {
    const char* what = run.kind == RunOutcome::Kind::limit ? "generate_trajectory was stopped: "
                                                           : "generate_trajectory raised an error: ";
    result.feedback = with_log(what + run.message + arguments_text(initial), sandbox);
    return result;
  }
  TrajectoryReading reading = read_trajectory(sandbox.state(), sandbox.result_index(), p.rules);
  sandbox.release_results();
  if (!reading.ok()) {
    result.feedback = with_log(reading.feedback() + arguments_text(initial), sandbox);
    return result;
  }
  result.ok = true;
  result.waypoints = std::move(reading.waypoints);
  return result;
}

}  // namespace

CallResult call_program(LoadedProgram& program, const State& initial) {
  return isolated(
      program.config, 2, program.rules.max_waypoints,
      [&](ChildChannel& channel) { return call_in_child(program, initial, channel); },
      [](int done) { return done == 0 ? Part::top_level : Part::call; }, arguments_text(initial));
}

}  // namespace lwm::lua
