// lwm_bench: env steps per second of metaworld/reach (loaded from its plugin, as the runner
// does) next to a bare Bullet world stepping the same scene with the same substeps (no IK, no
// observation, no reward), measured in the same run, interleaved episode by episode so that
// machine load hits both alike. Prints both rates and their ratio (task / bare).
//
//   lwm_bench [--episodes N] [--plugin-dir DIR] [--assets DIR]
#include <lwm/controllers.hpp>
#include <lwm/physics.hpp>
#include <lwm/plugin.hpp>
#include <lwm/task.hpp>

#include <boost/dll/import.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

}  // namespace

int main(int argc, char** argv) {
  int episodes = 20;
  std::string plugin_dir = LWM_PLUGIN_DIR, assets = LWM_ASSET_DIR;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--episodes")) episodes = std::max(1, std::atoi(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--plugin-dir")) plugin_dir = argv[i + 1];
    else if (!std::strcmp(argv[i], "--assets")) assets = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: lwm_bench [--episodes N] [--plugin-dir DIR] [--assets DIR]\n");
      return 2;
    }
  }
  try {
    // The task, through its plugin.
    const std::filesystem::path lib = std::filesystem::path(plugin_dir) / "lwm_family_metaworld.so";
    auto create = boost::dll::import_alias<lwm::Factory>(lib, "lwm_create",
                                                         boost::dll::load_mode::rtld_now);
    lwm::HostContext host{assets};
    std::unique_ptr<lwm::Plugin> plugin(create(lwm::Params(std::map<std::string, std::string>{{"partially_observable", "false"}}), host));
    auto* family = dynamic_cast<lwm::TaskFamily*>(plugin.get());
    if (!family) throw std::runtime_error(lib.string() + " does not make a TaskFamily");
    std::unique_ptr<lwm::Task> task = family->make_task("reach");
    const int horizon = task->spec().horizon;
    const int substeps = static_cast<int>(std::lround(task->spec().control_dt / 0.0025));

    // The bare world: same scene, the arm held by its servos in the same start posture.
    const lwm::SceneDesc scene =
        lwm::load_scene(std::filesystem::path(assets) / "scenes/metaworld/reach.xml", assets);
    lwm::PhysicsWorld bare(scene);
    {
      lwm::ArmSpec spec = lwm::arm_spec(scene.robots[0], "hand", "tcp");
      spec.force_scale = 5.0;
      spec.rest = Eigen::VectorXd(7);
      spec.rest << 1.57, -1.0, 0.0, 1.5, 0.0, 1.0, 0.0;
      lwm::Arm arm(bare, scene.robots[0].links, spec);
      Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
      start.linear() = lwm::Vec3(-1, 1, -1).asDiagonal();
      start.translation() = lwm::Vec3(0, 0.6, 0.2);
      lwm::IkOptions o;
      o.max_iterations = 300;
      arm.place(lwm::solve_ik(arm.chain(), start, spec.rest, o).q, 0.0);
    }

    lwm::Action fixed(4);
    fixed << 0.2, 0.1, 0.05, -1.0;  // a slow drift that stays clear of the walls
    double task_time = 0, reset_time = 0, bare_time = 0, sink = 0;
    long task_steps = 0, bare_steps = 0;
    for (int e = 0; e < episodes; ++e) {
      auto t0 = Clock::now();
      task->reset(static_cast<std::uint64_t>(e));
      reset_time += seconds(t0);
      t0 = Clock::now();
      for (int t = 0; t < horizon; ++t) sink += task->step(fixed).reward;
      task_time += seconds(t0);
      task_steps += horizon;

      t0 = Clock::now();
      for (int t = 0; t < horizon; ++t) bare.step(substeps);
      bare_time += seconds(t0);
      bare_steps += horizon;
      if (!bare.healthy()) throw std::runtime_error("bare world: " + bare.fault());
    }
    const double task_rate = task_steps / task_time, bare_rate = bare_steps / bare_time;
    std::printf("metaworld/reach, %d episodes x %d steps, %d substeps of 2.5 ms per step\n",
                episodes, horizon, substeps);
    std::printf("  task (plugin: IK + servos + obs + reward): %8.0f env steps/s\n", task_rate);
    std::printf("  bare Bullet world, same scene and substeps,\n"
                "    arm held by its servos, nothing else:      %8.0f env steps/s\n",
                bare_rate);
    std::printf("  ratio task / bare:                          %8.3f\n", task_rate / bare_rate);
    std::printf("  reset (rebuild + 50 settling steps):        %8.2f ms each\n",
                1e3 * reset_time / episodes);
    std::printf("  task including resets:                      %8.0f env steps/s\n",
                task_steps / (task_time + reset_time));
    if (sink < 0) std::printf("(reward sum %g)\n", sink);  // keeps the loop observable
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lwm_bench: %s\n", e.what());
    return 1;
  }
}
