// codespace/lua: runs world-model programs in an embedded, sandboxed Lua 5.4 (DESIGN.md §5).
// Each compile() builds a fresh Lua state and loads the program into it; no program code ever
// runs in this process. The top-level code runs in a child process (lua_isolation.hpp) to check
// it; each call runs in a child of its own, forked from the compiled state, which runs the
// top-level code again and then generate_trajectory. So every call starts from the same state:
// globals a call sets are gone in the next one (docs/llm.md, "What a program can rely on").
#include "lua_isolation.hpp"
#include "lua_sandbox.hpp"
#include "trajectory_reader.hpp"

#include <lwm/error.hpp>
#include <lwm/stage.hpp>
#include <lwm/text_limits.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace lwm::lua {
namespace {

constexpr const char* kEntryPoint = "generate_trajectory";
constexpr const char* kChunkName = "program";

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return s;
}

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
  return "\n(called as generate_trajectory(" + vec_text(s.obj) + ", " + vec_text(s.goal) + ", " +
         vec_text(s.ee) + ", " + g + "))";
}

struct Settings {
  SandboxConfig sandbox;
  std::size_t max_waypoints = 1000;
  double bounds_tolerance = 0.0;
  std::size_t max_source_bytes = 256u << 10;
};

// How long after a phase's timeout_s the parent kills the child: the child's own clock checks
// stop ordinary programs at timeout_s and report them with a traceback; this grace lets that
// report arrive even on a loaded machine.
constexpr double kKillGrace_s = 0.5;

ChildLimits child_limits(const Settings& s, int phases) {
  ChildLimits l;
  l.phase_s = s.sandbox.timeout_s + kKillGrace_s;
  l.cpu_s = phases * s.sandbox.timeout_s + 2.0;
  l.extra_bytes = 2 * s.sandbox.memory_bytes + (64u << 20);
  l.max_report_bytes = 64 + 2 * kMaxFeedbackBytes + s.max_waypoints * 10 * sizeof(double);
  return l;
}

/// Which part of the program's code a child was running.
enum class Part { top_level, call };

/// Feedback for a child that did not report: killed at its deadline, died, or never started.
std::string unreported(const ChildRun& run, Part part, const Settings& s) {
  const char* who = part == Part::call ? "generate_trajectory was stopped: "
                                       : "the program's top-level code was stopped: ";
  switch (run.end) {
    case ChildEnd::deadline:
      return who + limit_text(Limit::time, s.sandbox) +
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
CallResult isolated(const Settings& s, int phases, std::size_t max_waypoints, Body body,
                    Part (*part_of)(int phases_done), const std::string& suffix) {
  const ChildRun run = run_in_child(child_limits(s, phases), [&](ChildChannel& channel) {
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
    result.feedback = unreported(run, part_of(run.phases_done), s) + suffix;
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

class LuaTrajectoryFn final : public TrajectoryFn {
 public:
  LuaTrajectoryFn(std::unique_ptr<Sandbox> sandbox, TrajectoryRules rules, Settings settings)
      : sandbox_(std::move(sandbox)), rules_(std::move(rules)), s_(std::move(settings)) {}

  // Each call forks from the compiled state: the child runs the top-level code (phase 1), then
  // generate_trajectory (phase 2); nothing it does reaches this process or the next call.
  CallResult call(const State& initial) override {
    return isolated(
        s_, 2, rules_.max_waypoints, [&](ChildChannel& channel) { return in_child(initial, channel); },
        [](int done) { return done == 0 ? Part::top_level : Part::call; }, arguments_text(initial));
  }

 private:
  CallResult in_child(const State& initial, ChildChannel& channel) {
    CallResult result = check_top_level(*sandbox_);
    if (!result.ok) {
      result.feedback += " (the top-level code runs again, from the compiled program, before "
                         "each call)" + arguments_text(initial);
      return result;
    }
    channel.next_phase();
    result = CallResult{};
    try {
      const RunOutcome run = sandbox_->call(initial);
      if (!run.ok()) {
        const char* what = run.kind == RunOutcome::Kind::limit
                               ? "generate_trajectory was stopped: "
                               : "generate_trajectory raised an error: ";
        result.feedback = with_log(what + run.message + arguments_text(initial), *sandbox_);
        return result;
      }
      TrajectoryReading reading =
          read_trajectory(sandbox_->state(), sandbox_->result_index(), rules_);
      sandbox_->release_results();
      if (!reading.ok()) {
        result.feedback = with_log(reading.feedback() + arguments_text(initial), *sandbox_);
        return result;
      }
      result.ok = true;
      result.waypoints = std::move(reading.waypoints);
    } catch (const std::exception& e) {
      result = CallResult{};
      result.feedback = std::string("internal error in codespace/lua: ") + e.what();
    }
    return result;
  }

  std::unique_ptr<Sandbox> sandbox_;  // holds the loaded program; only children run it
  TrajectoryRules rules_;
  Settings s_;
};

class LuaCodeSpace final : public CodeSpace {
 public:
  LuaCodeSpace(const Params& params, const HostContext&) {
    const long memory_mb = params.integer("memory_mb");
    const long budget = params.integer("instruction_budget");
    const double timeout = params.num("timeout_s");
    const long max_waypoints = params.integer("max_waypoints");
    const double tolerance = params.num("bounds_tolerance");
    const long source_kb = params.integer("max_source_kb");
    if (memory_mb < 1 || memory_mb > 4096)
      throw Error("codespace/lua: memory_mb = " + std::to_string(memory_mb) +
                  " is outside [1, 4096]");
    if (budget < 1000)
      throw Error("codespace/lua: instruction_budget = " + std::to_string(budget) +
                  " is below the minimum of 1000");
    if (!(timeout > 0.0) || !std::isfinite(timeout))
      throw Error("codespace/lua: timeout_s must be a positive number of seconds");
    if (max_waypoints < 1)
      throw Error("codespace/lua: max_waypoints must be at least 1");
    if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
      throw Error("codespace/lua: bounds_tolerance must be a non-negative distance in metres");
    if (source_kb < 1) throw Error("codespace/lua: max_source_kb must be at least 1");
    s_.sandbox.memory_bytes = static_cast<std::size_t>(memory_mb) << 20;
    s_.sandbox.instruction_budget = budget;
    s_.sandbox.timeout_s = timeout;
    s_.sandbox.seed = params.integer("seed");
    s_.max_waypoints = static_cast<std::size_t>(max_waypoints);
    s_.bounds_tolerance = tolerance;
    s_.max_source_bytes = static_cast<std::size_t>(source_kb) << 10;
  }

  // Thread-safe: the code space holds no mutable state; each compile owns its Lua state, and
  // children only ever change their own copy of it.
  CompileResult compile(const Program& program, const TaskSpec& task) override {
    CompileResult result;
    try {
      result = compile_or_explain(program, task);
    } catch (const std::exception& e) {
      result = CompileResult{};
      result.feedback = std::string("internal error in codespace/lua: ") + e.what();
    }
    return result;
  }

 private:
  CompileResult compile_or_explain(const Program& program, const TaskSpec& task) {
    CompileResult result;
    const std::string language = lowercase(program.language);
    if (!language.empty() && language != "lua") {
      result.feedback = "this code space runs Lua 5.4, but the program is written in '" +
                        program.language + "'; write generate_trajectory in Lua";
      return result;
    }
    if (program.source.size() > s_.max_source_bytes) {
      result.feedback = "the program is " + std::to_string(program.source.size()) +
                        " bytes long; at most " + std::to_string(s_.max_source_bytes) +
                        " are accepted (parameter max_source_kb)";
      return result;
    }
    std::string why;
    std::unique_ptr<Sandbox> sandbox = Sandbox::open(s_.sandbox, &why);
    if (!sandbox) {
      result.feedback = "the Lua sandbox could not start: " + why;
      return result;
    }
    // Parsing runs no program code, so it happens here; the top-level code runs in a child.
    const RunOutcome load = sandbox->load_chunk(program.source, kChunkName);
    if (!load.ok()) {
      result.feedback = (load.kind == RunOutcome::Kind::syntax
                             ? "the program does not compile: "
                             : "the program's text could not be loaded: ") +
                        load.message;
      if (load.kind == RunOutcome::Kind::syntax && program.source.find("```") != std::string::npos)
        result.feedback += " (the text contains ``` markdown fences: send only the Lua code)";
      return result;
    }
    Sandbox& loaded = *sandbox;
    const CallResult top = isolated(
        s_, 1, 0, [&](ChildChannel&) { return check_top_level(loaded); },
        [](int) { return Part::top_level; }, "");
    if (!top.ok) {
      result.feedback = top.feedback;
      return result;
    }
    TrajectoryRules rules;
    rules.max_waypoints = s_.max_waypoints;
    rules.workspace = task.workspace;
    // A task that declares no workspace (an empty box) gets no bounds check.
    rules.check_workspace = (task.workspace.hi.array() > task.workspace.lo.array()).all();
    rules.tolerance = s_.bounds_tolerance;
    result.fn = std::make_shared<LuaTrajectoryFn>(std::move(sandbox), rules, s_);
    return result;
  }

  Settings s_;
};

}  // namespace
}  // namespace lwm::lua

LWM_PLUGIN(lwm::lua::LuaCodeSpace, "codespace", "lua", "1.0",
           "Embedded Lua 5.4 sandbox: text chunks only, allow-listed environment, memory cap, "
           "instruction budget and wall-clock limit; validates the returned waypoints",
           {"memory_mb", "int", "64",
            "memory cap of one compiled program's Lua state, in MiB (allocator-enforced)"},
           {"instruction_budget", "int", "30000000",
            "Lua VM instructions allowed per compile or call (counted by a hook)"},
           {"timeout_s", "double", "1.0",
            "wall-clock limit per compile or call, in seconds (its process is killed 0.5 s "
            "later)"},
           {"max_waypoints", "int", "1000", "most waypoints a program may return"},
           {"bounds_tolerance", "double", "0.01",
            "how far (m) an end-effector waypoint may lie outside the task workspace"},
           {"seed", "int", "0",
            "math.random seed, applied when the state is created and before every call"},
           {"max_source_kb", "int", "256", "largest program text accepted, in KiB"})
