// codespace/lua: runs world-model programs in an embedded, sandboxed Lua 5.4 (DESIGN.md §5).
// Each compile() builds a fresh Lua state, so programs never see each other; the compiled
// function keeps its state and is called once per episode.
#include "lua_sandbox.hpp"
#include "trajectory_reader.hpp"

#include <lwm/error.hpp>
#include <lwm/stage.hpp>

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
std::string with_log(std::string text, const std::string& log) {
  if (log.empty()) return text;
  text += "\nThe program printed:\n";
  text += log;
  if (text.back() != '\n') text += "\n[output truncated]";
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

class LuaTrajectoryFn final : public TrajectoryFn {
 public:
  LuaTrajectoryFn(std::unique_ptr<Sandbox> sandbox, TrajectoryRules rules)
      : sandbox_(std::move(sandbox)), rules_(std::move(rules)) {}

  CallResult call(const State& initial) override {
    CallResult result;
    try {
      const RunOutcome run = sandbox_->call(initial);
      if (!run.ok()) {
        const char* what = run.kind == RunOutcome::Kind::limit
                               ? "generate_trajectory was stopped: "
                               : "generate_trajectory raised an error: ";
        result.feedback = with_log(what + run.message + arguments_text(initial), sandbox_->log());
        return result;
      }
      TrajectoryReading reading =
          read_trajectory(sandbox_->state(), sandbox_->result_index(), rules_);
      sandbox_->release_results();
      if (!reading.ok()) {
        result.feedback = with_log(reading.feedback() + arguments_text(initial), sandbox_->log());
        return result;
      }
      result.ok = true;
      result.waypoints = std::move(reading.waypoints);
    } catch (const std::exception& e) {
      sandbox_->release_results();
      result = CallResult{};
      result.feedback = std::string("internal error in codespace/lua: ") + e.what();
    }
    return result;
  }

 private:
  std::unique_ptr<Sandbox> sandbox_;
  TrajectoryRules rules_;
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

  // Thread-safe: the code space holds no mutable state; each compile owns its Lua state.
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
    const RunOutcome run = sandbox->run_chunk(program.source, kChunkName);
    switch (run.kind) {
      case RunOutcome::Kind::ok:
        break;
      case RunOutcome::Kind::syntax:
        result.feedback = "the program does not compile: " + run.message;
        if (program.source.find("```") != std::string::npos)
          result.feedback += " (the text contains ``` markdown fences: send only the Lua code)";
        return result;
      case RunOutcome::Kind::runtime:
        result.feedback = with_log(
            "the program's top-level code raised an error: " + run.message, sandbox->log());
        return result;
      case RunOutcome::Kind::limit:
        result.feedback = with_log("the program's top-level code was stopped: " + run.message,
                                   sandbox->log());
        return result;
    }
    const std::string found = sandbox->bind_function(kEntryPoint);
    if (!found.empty()) {
      result.feedback = std::string("the program does not define a global function ") +
                        kEntryPoint + "(init_obj, goal, init_ee, init_gripper) (" + kEntryPoint +
                        " is " + found +
                        "); define it at the top level as `function " + kEntryPoint +
                        "(init_obj, goal, init_ee, init_gripper) ... end`, not as a local";
      return result;
    }
    TrajectoryRules rules;
    rules.max_waypoints = s_.max_waypoints;
    rules.workspace = task.workspace;
    // A task that declares no workspace (an empty box) gets no bounds check.
    rules.check_workspace = (task.workspace.hi.array() > task.workspace.lo.array()).all();
    rules.tolerance = s_.bounds_tolerance;
    result.fn = std::make_shared<LuaTrajectoryFn>(std::move(sandbox), rules);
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
           {"timeout_s", "double", "1.0", "wall-clock limit per compile or call, in seconds"},
           {"max_waypoints", "int", "1000", "most waypoints a program may return"},
           {"bounds_tolerance", "double", "0.01",
            "how far (m) an end-effector waypoint may lie outside the task workspace"},
           {"seed", "int", "0",
            "math.random seed, applied when the state is created and before every call"},
           {"max_source_kb", "int", "256", "largest program text accepted, in KiB"})
