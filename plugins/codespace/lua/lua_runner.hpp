#pragma once
// codespace/lua: compiles and calls one program, every piece of its code in a child process of
// the caller (lua_isolation.hpp). The caller keeps the loaded program: a Lua state with the
// chunk parsed and its top-level code never run there. A compile runs the top-level code in a
// child to check it; each call forks a child from the loaded program, which runs the top-level
// code again and then generate_trajectory. So every call starts from the same compiled state.
// The code space does this inside its server process (lua_server.hpp).
#include "lua_sandbox.hpp"
#include "trajectory_reader.hpp"

#include <lwm/stage.hpp>

#include <memory>
#include <string>

namespace lwm::lua {

/// How long after a phase's timeout_s a child is killed: the child's own clock checks stop
/// ordinary programs at timeout_s and report them with a traceback; this grace lets that report
/// arrive even on a loaded machine.
constexpr double kKillGrace_s = 0.5;

struct LoadedProgram {
  std::unique_ptr<Sandbox> sandbox;  ///< the chunk loaded; only children run it
  SandboxConfig config;
  TrajectoryRules rules;
};

/// Loads `source` and checks its top-level code and entry point in a child. On success `out`
/// holds the loaded program and the result is ok; otherwise the result's feedback says why.
CallResult compile_program(const std::string& source, const SandboxConfig& config,
                           const TrajectoryRules& rules, std::unique_ptr<LoadedProgram>& out);

/// Calls generate_trajectory on `initial` in a child forked from `program`.
CallResult call_program(LoadedProgram& program, const State& initial);

}  // namespace lwm::lua
