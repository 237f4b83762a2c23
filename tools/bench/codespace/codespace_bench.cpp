// lwm_bench_codespace: what running every program call in a forked child costs
// (plugins/codespace/lua/lua_isolation.hpp, lua_server.hpp). Side by side, in one run and
// interleaved round by round so that machine load hits every variant alike:
//   in-process   the old design: the compiled state's generate_trajectory called directly
//                (Sandbox::call and the trajectory reader, no process);
//   bare fork    a child of this process that reports nothing at once;
//   forked call  codespace/lua's TrajectoryFn::call through the plugin: a request to the code
//                space's server, which forks a child that runs the top-level code again,
//                generate_trajectory and the reader, and sends the answer back.
// The same for compiles. Then again with this process holding a touched ballast: fork copies
// page tables, so a bare fork's cost grows with the resident memory of the process that forks,
// while the code space's server stays as small as this process was when the code space was made
// ("made after" is a code space created once the ballast is there).
// Prints the median over rounds of each variant's mean time and its ratio to in-process.
//
//   lwm_bench_codespace [--program FILE.lua] [--rounds N] [--calls N] [--ballast-mb M]
#include "lua_isolation.hpp"
#include "lua_sandbox.hpp"
#include "trajectory_reader.hpp"

#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Variant {
  std::string name;
  std::function<void()> once;   // one call or compile
  std::vector<double> round_us;  // mean per round
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

void measure(std::vector<Variant>& variants, int rounds, int per_round) {
  for (auto& v : variants) v.round_us.clear();
  for (int r = 0; r < rounds; ++r)
    for (auto& v : variants) {
      const auto t0 = Clock::now();
      for (int i = 0; i < per_round; ++i) v.once();
      v.round_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() /
                           per_round);
    }
}

void print(const char* title, const std::vector<Variant>& variants) {
  std::printf("\n%s\n  %-14s %12s %10s\n", title, "variant", "median us", "ratio");
  const double base = median(variants.front().round_us);
  for (const auto& v : variants) {
    const double m = median(v.round_us);
    std::printf("  %-14s %12.1f %9.1fx\n", v.name.c_str(), m, m / base);
  }
}

std::size_t resident_mb() {
  std::ifstream f("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  f >> size >> resident;
  return resident * 4096 / (1u << 20);
}

}  // namespace

int main(int argc, char** argv) {
  std::string file = std::string(LWM_ASSET_DIR) + "/programs/metaworld/pick-place.lua";
  int rounds = 15, calls = 40;
  std::size_t ballast_mb = 1024;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--program" && more) file = argv[++i];
    else if (a == "--rounds" && more) rounds = std::max(1, std::atoi(argv[++i]));
    else if (a == "--calls" && more) calls = std::max(1, std::atoi(argv[++i]));
    else if (a == "--ballast-mb" && more) ballast_mb = std::strtoul(argv[++i], nullptr, 10);
    else {
      std::fprintf(stderr, "usage: %s [--program FILE.lua] [--rounds N] [--calls N] [--ballast-mb M]\n", argv[0]);
      return 2;
    }
  }
  std::ifstream in(file);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", file.c_str());
    return 1;
  }
  std::stringstream text;
  text << in.rdbuf();
  lwm::Program program;
  program.source = text.str();
  program.origin = file;

  lwm::TaskSpec task;
  task.family = "bench";
  task.name = "program";  // no workspace: no bounds check
  lwm::State s;
  s.ee = lwm::Vec3(0.0, 0.6, 0.2);
  s.obj = lwm::Vec3(0.05, 0.7, 0.02);
  s.goal = lwm::Vec3(-0.1, 0.8, 0.2);

  // In-process: one Sandbox, its top-level code run once, the function called again and again.
  lwm::lua::SandboxConfig config;
  std::string why;
  auto sandbox = lwm::lua::Sandbox::open(config, &why);
  if (!sandbox || !sandbox->run_chunk(program.source, "program").ok() ||
      !sandbox->bind_function("generate_trajectory").empty()) {
    std::fprintf(stderr, "the program does not run in-process: %s\n", why.c_str());
    return 1;
  }
  lwm::lua::TrajectoryRules rules;
  rules.check_workspace = false;
  std::size_t sink = 0;
  auto in_process_call = [&] {
    if (!sandbox->call(s).ok()) std::abort();
    sink += lwm::lua::read_trajectory(sandbox->state(), sandbox->result_index(), rules).waypoints.size();
    sandbox->release_results();
  };
  auto in_process_compile = [&] {
    auto sb = lwm::lua::Sandbox::open(config, &why);
    if (!sb->run_chunk(program.source, "program").ok() || !sb->bind_function("generate_trajectory").empty())
      std::abort();
  };
  auto bare_fork = [] {
    lwm::lua::ChildLimits l;
    if (lwm::lua::run_in_child(l, [](lwm::lua::ChildChannel& c) { c.report(""); }).end !=
        lwm::lua::ChildEnd::reported)
      std::abort();
  };

  lwm::PluginHost host(lwm::PluginHost::default_search_path({LWM_PLUGIN_DIR}));
  auto cs = host.create<lwm::CodeSpace>("codespace", "lua", {});
  lwm::CompileResult compiled = cs->compile(program, task);
  if (!compiled.ok()) {
    std::fprintf(stderr, "the program does not compile: %s\n", compiled.feedback.c_str());
    return 1;
  }
  auto fn = compiled.fn;
  auto forked_call = [&] {
    lwm::CallResult r = fn->call(s);
    if (!r.ok) {
      std::fprintf(stderr, "%s\n", r.feedback.c_str());
      std::abort();
    }
    sink += r.waypoints.size();
  };
  auto forked_compile = [&] {
    if (!cs->compile(program, task).ok()) std::abort();
  };

  std::printf("lwm_bench_codespace: %s, %d rounds of %d calls (compiles: %d per round)\n",
              file.c_str(), rounds, calls, std::max(1, calls / 4));
  std::vector<Variant> call_variants = {
      {"in-process", in_process_call, {}}, {"bare fork", bare_fork, {}}, {"forked call", forked_call, {}}};
  std::vector<Variant> compile_variants = {
      {"in-process", in_process_compile, {}}, {"forked", forked_compile, {}}};
  std::vector<char> ballast;
  std::shared_ptr<lwm::CodeSpace> late;
  std::shared_ptr<lwm::TrajectoryFn> late_fn;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      if (ballast_mb == 0) break;
      ballast.assign(ballast_mb << 20, 1);  // touched: resident
      late = host.create<lwm::CodeSpace>("codespace", "lua", {});
      late_fn = late->compile(program, task).fn;
      if (!late_fn) return 1;
      call_variants.push_back({"made after", [&] { sink += late_fn->call(s).waypoints.size(); }, {}});
    }
    char title[160];
    std::snprintf(title, sizeof title, "one call, parent resident %zu MB", resident_mb());
    measure(call_variants, rounds, calls);
    print(title, call_variants);
    std::snprintf(title, sizeof title, "one compile, parent resident %zu MB", resident_mb());
    measure(compile_variants, rounds, std::max(1, calls / 4));
    print(title, compile_variants);
  }
  sink += ballast.empty() ? 0 : static_cast<std::size_t>(ballast[ballast.size() / 2]);
  std::printf("\n(%zu waypoints read)\n", sink);
  return 0;
}
