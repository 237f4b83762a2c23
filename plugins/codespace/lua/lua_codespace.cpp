// codespace/lua: runs world-model programs in an embedded, sandboxed Lua 5.4 (docs/llm.md).
// No program code ever runs in this process. The code space's server process (lua_server.hpp)
// holds each compiled program, loaded into a fresh Lua state; the top-level code runs in a child
// of the server to check it, and each call runs in a child of its own, forked from the compiled
// state, which runs the top-level code again and then generate_trajectory (lua_runner.hpp). So
// every call starts from the same state: globals a call sets are gone in the next one.
#include "lua_runner.hpp"
#include "lua_server.hpp"

#include <lwm/error.hpp>
#include <lwm/param_table.hpp>
#include <lwm/stage.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>
#include <string>

namespace lwm::lua {
namespace {

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return s;
}

struct Settings {
  SandboxConfig sandbox;
  std::size_t max_waypoints = 1000;
  double bounds_tolerance = 0.0;
  std::size_t max_source_bytes = 256u << 10;
};

/// A program loaded in the server; calls go there. Outlives its CodeSpace (it shares the server)
/// and holds this plugin's library (compile() ties it to it), so it works after the code space
/// and the host are gone.
class LuaTrajectoryFn final : public TrajectoryFn {
 public:
  LuaTrajectoryFn(std::shared_ptr<LuaServer> server, std::uint32_t id, SandboxConfig config)
      : server_(std::move(server)), id_(id), config_(config) {}
  ~LuaTrajectoryFn() override { server_->release(id_); }

  CallResult call(const State& initial) override { return server_->call(id_, initial, config_); }

 private:
  std::shared_ptr<LuaServer> server_;
  std::uint32_t id_;
  SandboxConfig config_;
};

/// The plugin's parameters as declared.
struct Options {
  long memory_mb, instruction_budget;
  double timeout_s;
  long max_waypoints;
  double bounds_tolerance;
  long seed, max_source_kb;
};

const ParamTable<Options>& options_table() {
  using O = Options;
  static const ParamTable<Options> t =
      ParamTable<Options>()
          .add("memory_mb", &O::memory_mb, "64", "[1, 4096]",
               "memory cap of one compiled program's Lua state, in MiB (allocator-enforced)")
          .add("instruction_budget", &O::instruction_budget, "30000000", "[1000, inf)",
               "Lua VM instructions allowed per compile or call (counted by a hook)")
          .add("timeout_s", &O::timeout_s, "1.0", "(0, 3600]",
               "wall-clock limit per compile or call, in seconds (its process is killed 0.5 s later)")
          .add("max_waypoints", &O::max_waypoints, "1000", "[1, 1000000]", "most waypoints a program may return")
          .add("bounds_tolerance", &O::bounds_tolerance, "0.01", "[0, inf)",
               "how far (m) an end-effector waypoint may lie outside the task workspace")
          .add("seed", &O::seed, "0", "", "math.random seed, applied when the state is created and before every call")
          .add("max_source_kb", &O::max_source_kb, "256", "[1, 65536]", "largest program text accepted, in KiB");
  return t;
}

class LuaCodeSpace final : public CodeSpace {
 public:
  LuaCodeSpace(const Params& params, const HostContext& context) : library_(context.library) {
    const Options o = options_table().parse(params);
    s_.sandbox.memory_bytes = static_cast<std::size_t>(o.memory_mb) << 20;
    s_.sandbox.instruction_budget = o.instruction_budget;
    s_.sandbox.timeout_s = o.timeout_s;
    s_.sandbox.seed = o.seed;
    s_.max_waypoints = static_cast<std::size_t>(o.max_waypoints);
    s_.bounds_tolerance = o.bounds_tolerance;
    s_.max_source_bytes = static_cast<std::size_t>(o.max_source_kb) << 10;
    // Now, while this process is as small as it will ever be: every later fork is the server's.
    server_ = LuaServer::start();
  }

  // Thread-safe: the server takes one request at a time; each compile gets a Lua state of its own.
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
    TrajectoryRules rules;
    rules.max_waypoints = s_.max_waypoints;
    rules.workspace = task.workspace;
    // A task that declares no workspace (an empty box) gets no bounds check.
    rules.check_workspace = (task.workspace.hi.array() > task.workspace.lo.array()).all();
    rules.tolerance = s_.bounds_tolerance;
    LuaServer::Compiled compiled = server_->compile(program.source, s_.sandbox, rules);
    if (!compiled.result.ok) {
      result.feedback = std::move(compiled.result.feedback);
      return result;
    }
    result.fn = tie_to_library(std::make_unique<LuaTrajectoryFn>(server_, compiled.id, s_.sandbox), library_);
    return result;
  }

  LibraryHandle library_;  ///< this plugin's library, for what compile() hands out
  Settings s_;
  std::shared_ptr<LuaServer> server_;
};

}  // namespace
}  // namespace lwm::lua

LWM_PLUGIN_TABLE(lwm::lua::LuaCodeSpace, "codespace", "lua", "1.0",
                 "Embedded Lua 5.4 sandbox: text chunks only, allow-listed environment, memory cap, "
                 "instruction budget and wall-clock limit; validates the returned waypoints",
                 lwm::lua::options_table())
