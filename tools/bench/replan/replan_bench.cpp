// lwm_bench_replan: how long the feedback stage and an OMPL replan take on metaworld/reach-wall,
// next to what they save, measured in one run on the same episodes. For every episode seed, a
// plan that runs straight through the wall (down in front of it, across at z = 0.08, up to the
// goal) is swept (the feedback check) and repaired by detour_waypoints with each planner; the
// medians are printed with their ratio to one episode's simulated steps (100 env steps with the
// arm moving), so the cost reads as "a fraction of an episode".
//
// Then, end to end on reach-wall and the dynamic-environment variants (docs/dynamic.md), the
// lwm-feedback stages (reference world model, lua, linear, newton, feedback/fcl, replan/ompl)
// run episodes through the EpisodeRunner: the program's compile and per-episode call cost, the
// replans (OMPL detours after an obstacle appeared) and their time, next to the episode's.
//
//   lwm_bench_replan [--episodes N] [--planners A,B,...] [--time-limit S] [--plugin-dir DIR]
//                    [--run-episodes N] [--tasks family/a,family/b,...]
#include <lwm/episode_runner.hpp>
#include <lwm/physics.hpp>
#include <lwm/planning.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/task.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;
using lwm::Vec3;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(at);
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

lwm::Trajectory through_the_wall(const lwm::State& s) {
  lwm::Trajectory w(4, s);
  w[1].ee = Vec3(0.1, 0.62, 0.08);
  w[2].ee = Vec3(0.1, s.goal.y(), 0.08);
  w[3].ee = s.goal;
  return w;
}

std::vector<Vec3> dense(const lwm::Trajectory& w, double step) {
  std::vector<Vec3> out{w.front().ee};
  for (std::size_t k = 1; k < w.size(); ++k) {
    const Vec3 a = w[k - 1].ee, b = w[k].ee;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int j = 1; j <= n; ++j) out.push_back(a + (b - a) * (static_cast<double>(j) / n));
  }
  return out;
}

// The program's cost and the replans of the lwm-feedback stages on `name`, one table row.
void end_to_end(lwm::PluginHost& host, const std::string& name, int episodes, double time_limit) {
  auto family = host.create<lwm::TaskFamily>("family", name.substr(0, name.find('/')));
  std::unique_ptr<lwm::Task> task = family->make_task(name.substr(name.find('/') + 1));
  lwm::Stages st;
  st.world_model = host.create<lwm::WorldModel>("world_model", "reference");
  st.codespace = host.create<lwm::CodeSpace>("codespace", "lua");
  st.upsample = host.create<lwm::Upsampler>("upsample", "linear");
  st.action = host.create<lwm::ActionPlanner>("action", "newton");
  st.feedback = host.create<lwm::FeedbackMonitor>("feedback", "fcl");
  st.replan = host.create<lwm::Replanner>("replan", "ompl", {{"time_limit", std::to_string(time_limit)}});
  lwm::RunConfig run;
  run.episodes = episodes;
  lwm::EpisodeRunner runner(*task, st, run);
  auto t0 = Clock::now();
  const lwm::ProgramRecord& program = runner.prepare();
  const double prepare_s = seconds(t0);
  if (!program.ok) throw std::runtime_error(name + ": " + program.error);
  // The call alone, on each episode's initial state (what every episode pays).
  const lwm::CompileResult compiled = st.codespace->compile({"lua", program.source, program.origin}, task->spec());
  std::vector<double> call_s, replan_s, episode_s;
  int successes = 0, replans = 0;
  for (int e = 0; e < episodes; ++e) {
    task->reset(lwm::episode_seed(run.seed, e));
    const lwm::State s0 = task->state();
    t0 = Clock::now();
    for (int k = 0; k < 20; ++k) compiled.fn->call(s0);
    call_s.push_back(seconds(t0) / 20);
    const lwm::EpisodeRecord rec = runner.run_episode(e);
    successes += rec.success ? 1 : 0;
    replans += rec.replans;
    for (const auto& f : rec.feedback_records)
      if (f.replanned) replan_s.push_back(f.replan_s);
    episode_s.push_back(rec.wall_s);
  }
  const double ep = quantile(episode_s, 0.5);
  std::printf("| %s | %d/%d | %.2f | %.2f ms | %.1f us | %.1f ms | %.1f ms | %.1f ms | %.3f |\n", name.c_str(),
              successes, episodes, static_cast<double>(replans) / episodes, 1e3 * prepare_s,
              1e6 * quantile(call_s, 0.5), 1e3 * quantile(replan_s, 0.5), 1e3 * quantile(replan_s, 0.9), 1e3 * ep,
              ep > 0 ? quantile(replan_s, 0.5) / ep : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  int episodes = 30;
  double time_limit = 1.0;
  std::string plugin_dir = LWM_PLUGIN_DIR;
  int run_episodes = 20;
  std::vector<std::string> tasks = {"metaworld/reach-wall",          "metaworld/reach-dynamic",
                                    "metaworld/push-dynamic",        "metaworld/pick-place-dynamic",
                                    "metaworld/reach-wall-dynamic",  "metaworld/pick-place-wall-dynamic",
                                    "metaworld/button-press-dynamic", "maze/paper-dynamic",
                                    "maze/large-dynamic"};
  std::vector<std::string> planners = {"RRTConnect", "RRT", "KPIECE1", "BKPIECE1", "EST", "SBL", "PRM",
                                       "LazyPRM", "RRTstar", "BITstar"};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--episodes")) episodes = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--planners")) planners = split(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--time-limit")) time_limit = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--plugin-dir")) plugin_dir = argv[i + 1];
    else if (!std::strcmp(argv[i], "--run-episodes")) run_episodes = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--tasks")) tasks = split(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: lwm_bench_replan [--episodes N] [--planners A,B,...] [--time-limit S] "
                           "[--plugin-dir DIR] [--run-episodes N] [--tasks family/a,...]\n");
      return 2;
    }
  }
  try {
    for (const auto& p : planners) lwm::check_path_planner(p);
    lwm::PluginHost host({plugin_dir});
    auto family = host.create<lwm::TaskFamily>("family", "metaworld");
    std::unique_ptr<lwm::Task> task = family->make_task("reach-wall");

    // One episode's simulation, as the yardstick: 100 steps towards a point in front of the wall.
    std::vector<double> episode_s, sweep_s, scene_s;
    std::vector<std::vector<double>> plan_s(planners.size()), length(planners.size());
    std::vector<int> solved(planners.size(), 0);
    for (int e = 0; e < episodes; ++e) {
      task->reset(static_cast<std::uint64_t>(e));
      const lwm::State s = task->state();
      auto t0 = Clock::now();
      lwm::GripperScene scene(*task);
      scene_s.push_back(seconds(t0));
      const lwm::Trajectory w = through_the_wall(s);
      t0 = Clock::now();
      const lwm::PathHit hit = scene.sweep(dense(w, 0.01), 0.005);
      sweep_s.push_back(seconds(t0));
      if (!hit.hit) throw std::runtime_error("the bench plan does not hit the wall in episode " + std::to_string(e));
      for (std::size_t p = 0; p < planners.size(); ++p) {
        lwm::DetourOptions o;
        o.planner.planner = planners[p];
        o.planner.time_limit = time_limit;
        // Anytime planners would use the whole budget: cap them as a pipeline would for repeatability.
        if (planners[p] == "RRTstar" || planners[p] == "BITstar") o.planner.max_iterations = 2000;
        t0 = Clock::now();
        const lwm::DetourResult d = lwm::detour_waypoints(scene, s, w, 0, task->spec().workspace, o);
        const double dt = seconds(t0);
        if (!d.ok) continue;
        ++solved[p];
        plan_s[p].push_back(dt);
        double len = 0;
        for (std::size_t k = 1; k < d.waypoints.size(); ++k) len += (d.waypoints[k].ee - d.waypoints[k - 1].ee).norm();
        length[p].push_back(len);
      }
      // The yardstick, interleaved with the planning so that machine load hits both alike.
      t0 = Clock::now();
      for (int t = 0; t < 100; ++t) {
        const lwm::ActionModel& m = task->action_model();
        lwm::Action a = lwm::Action::Zero(m.dim());
        a[1] = t < 50 ? 0.3 : -0.3;
        m.set_gripper(a, 0.0);
        task->step(a);
      }
      episode_s.push_back(seconds(t0));
    }
    const double ep = quantile(episode_s, 0.5);
    std::printf("metaworld/reach-wall, %d episodes, time limit %.2f s per detour\n", episodes, time_limit);
    std::printf("one episode's simulation (100 steps): median %.2f ms\n", 1e3 * ep);
    std::printf("gripper scene (FCL mirror) built:      median %.3f ms (%.3f episodes)\n",
                1e3 * quantile(scene_s, 0.5), quantile(scene_s, 0.5) / ep);
    std::printf("feedback sweep of the plan (5 mm):     median %.3f ms (%.3f episodes)\n",
                1e3 * quantile(sweep_s, 0.5), quantile(sweep_s, 0.5) / ep);
    std::printf("\n| planner | solved | median replan | p90 | median / episode | median / RRTConnect | median path |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    const double base = quantile(plan_s[0], 0.5);
    for (std::size_t p = 0; p < planners.size(); ++p) {
      const double med = quantile(plan_s[p], 0.5);
      std::printf("| %s | %d/%d | %.1f ms | %.1f ms | %.3f | %.2f | %.3f m |\n", planners[p].c_str(), solved[p],
                  episodes, 1e3 * med, 1e3 * quantile(plan_s[p], 0.9), med / ep, base > 0 ? med / base : 0.0,
                  quantile(length[p], 0.5));
    }
    std::printf("\nEnd to end with the lwm-feedback stages (reference program, feedback/fcl, replan/ompl "
                "RRTConnect), %d episodes of run seed 0 per task:\n\n", run_episodes);
    std::printf("| task | success | replans / episode | program (read + compile) | program call | median replan "
                "| p90 replan | median episode | replan / episode |\n|---|---|---|---|---|---|---|---|---|\n");
    for (const std::string& t : tasks) end_to_end(host, t, run_episodes, time_limit);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lwm_bench_replan: %s\n", e.what());
    return 1;
  }
  return 0;
}
