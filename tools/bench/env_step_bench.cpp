// lwm_bench: env steps per second of every task of every family (each loaded through its
// plugin, as the runner does), next to a bare Bullet world stepping the same scene with the same
// substeps, measured in the same run and interleaved step by step so that machine load hits
// both alike. The bare world is the task's own scene description rebuilt outside the task:
// each episode it starts from the task's state after reset (joint positions, free-body poses),
// and every step its robot joints are servo-driven to where the task's robot is after the same
// step, so that both worlds make the same motion and solve the same contacts. The bare world has
// no controller (IK, Jacobians), no observation, no reward and no success rule; bodies the task
// moves itself (an obstacle that appears, the maze's agent) stay where they started. Prints both
// rates per task, their ratio, and a summary per family.
//
//   lwm_bench [--tasks SUBSTRING] [--episodes N] [--steps N] [--csv FILE]
#include <lwm/physics.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/task.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

/// A smooth, deterministic action: every channel a slow sine of amplitude 0.3, phases apart,
/// so that arms move without slamming into their limits.
lwm::Action wander(int dim, int t) {
  lwm::Action a(dim);
  for (int i = 0; i < dim; ++i) a[i] = 0.3 * std::sin(0.05 * t + 1.3 * i);
  return a;
}

/// The robot's links and joints in a scene, by name.
struct RobotNames {
  std::set<std::string> links, joints;
};

RobotNames robot_names(const lwm::SceneDesc& scene) {
  RobotNames n;
  for (const auto& robot : scene.robots)
    for (const auto& link : robot.links) {
      n.links.insert(link.name);
      if (!link.joint.name.empty()) n.joints.insert(link.joint.name);
    }
  return n;
}

/// Resets `bare` to the task's state after its reset: free-body poses and velocities, re-placed
/// fixtures, joint states.
void mirror_start(const lwm::PhysicsWorld& task, lwm::PhysicsWorld& bare, const RobotNames& robot) {
  bare.reset();
  for (int b = 0; b < task.body_count(); ++b) {
    const lwm::Body& body = task.body(b);
    if (robot.links.count(body.name)) continue;
    if (body.joint.type == lwm::Joint::Type::free)
      bare.set_body_pose(b, task.body_pose(b), task.body_linear_velocity(b), task.body_angular_velocity(b));
    else if (body.parent.empty() && body.joint.type == lwm::Joint::Type::fixed)
      bare.set_body_pose(b, task.body_pose(b));
  }
  for (int j = 0; j < task.joint_count(); ++j) bare.set_joint_state(j, task.joint_position(j), task.joint_velocity(j));
}

struct Row {
  std::string task;
  double task_rate = 0, bare_rate = 0, reset_ms = 0;
  long faults = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int episodes = 3, steps = 0;
  std::string filter, csv;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--episodes") && has_value) episodes = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--steps") && has_value) steps = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--tasks") && has_value) filter = argv[++i];
    else if (!std::strcmp(argv[i], "--csv") && has_value) csv = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: lwm_bench [--tasks SUBSTRING] [--episodes N] [--steps N (default: the horizon)] "
                   "[--csv FILE]\n");
      return 2;
    }
  }
  try {
    lwm::PluginHost host({LWM_PLUGIN_DIR}, lwm::HostContext{LWM_ASSET_DIR});
    std::vector<Row> rows;
    std::printf("%-36s %10s %10s %7s %9s\n", "task", "task st/s", "bare st/s", "ratio", "reset ms");
    for (const std::string& family_name : host.names("family")) {
      auto family = host.create<lwm::TaskFamily>("family", family_name);
      for (const std::string& name : family->task_names()) {
        const std::string full = family_name + "/" + name;
        if (!filter.empty() && full.find(filter) == std::string::npos) continue;
        std::unique_ptr<lwm::Task> task = family->make_task(name);
        const lwm::PhysicsWorld* world = task->physics();
        if (world == nullptr) continue;
        const lwm::TaskSpec& spec = task->spec();
        const int horizon = steps > 0 ? steps : spec.horizon;
        const int substeps = std::max(1, static_cast<int>(std::lround(spec.control_dt / world->options().dt)));
        const int dim = task->action_model().dim();

        lwm::PhysicsWorld bare(world->scene(), world->options());
        const RobotNames robot = robot_names(world->scene());
        std::vector<int> robot_joints;
        std::vector<double> targets, forces;
        for (int j = 0; j < world->joint_count(); ++j)
          if (robot.joints.count(world->joint(j).name)) {
            robot_joints.push_back(j);
            forces.push_back(world->joint(j).max_effort > 0 ? world->joint(j).max_effort : 100.0);
          }
        targets.resize(robot_joints.size());

        Row row{full};
        double task_time = 0, reset_time = 0, bare_time = 0, sink = 0;
        long task_steps = 0, bare_steps = 0;
        for (int e = 0; e < episodes; ++e) {
          auto t0 = Clock::now();
          task->reset(static_cast<std::uint64_t>(e));
          reset_time += seconds(t0);
          mirror_start(*world, bare, robot);
          // Step by step: the task, then the bare world following the task's robot motion with
          // its servos (so that both solve the same contacts), each timed on its own.
          for (int t = 0; t < horizon; ++t) {
            const lwm::Action a = wander(dim, t);
            t0 = Clock::now();
            const lwm::StepResult r = task->step(a);
            task_time += seconds(t0);
            sink += r.reward;
            ++task_steps;
            if (r.physics_fault) {
              ++row.faults;
              break;
            }
            for (std::size_t k = 0; k < robot_joints.size(); ++k) targets[k] = world->joint_position(robot_joints[k]);
            t0 = Clock::now();
            for (std::size_t k = 0; k < robot_joints.size(); ++k)
              bare.set_joint_servo(robot_joints[k], targets[k], 0.0, forces[k]);
            bare.step(substeps);
            bare_time += seconds(t0);
            ++bare_steps;
            if (!bare.healthy()) break;
          }
        }
        row.task_rate = task_steps / task_time;
        row.bare_rate = bare_steps / bare_time;
        row.reset_ms = 1e3 * reset_time / episodes;
        std::printf("%-36s %10.0f %10.0f %7.3f %9.2f%s\n", full.c_str(), row.task_rate, row.bare_rate,
                    row.task_rate / row.bare_rate, row.reset_ms,
                    row.faults ? (" (" + std::to_string(row.faults) + " physics faults)").c_str() : "");
        std::fflush(stdout);
        if (sink < -1e300) std::printf("(reward sum %g)\n", sink);  // keeps the loop observable
        rows.push_back(row);
      }
    }
    if (rows.empty()) throw std::runtime_error("no task matches '" + filter + "'");
    std::printf("\n%d episodes per task; task = plugin step (controller, obs, reward, success),\n"
                "bare = Bullet stepping the same scene with the same substeps, robot servo-driven along the task's motion.\n\n",
                episodes);
    std::printf("%-10s %5s %22s %15s %12s\n", "family", "tasks", "task env steps/s", "ratio geo-mean", "lowest ratio");
    for (std::size_t i = 0; i < rows.size();) {
      const std::string family = rows[i].task.substr(0, rows[i].task.find('/'));
      double lo = 1e18, hi = 0, log_sum = 0, min_ratio = 1e9;
      std::size_t n = 0;
      for (; i < rows.size() && rows[i].task.rfind(family + "/", 0) == 0; ++i, ++n) {
        const double ratio = rows[i].task_rate / rows[i].bare_rate;
        lo = std::min(lo, rows[i].task_rate);
        hi = std::max(hi, rows[i].task_rate);
        log_sum += std::log(ratio);
        min_ratio = std::min(min_ratio, ratio);
      }
      std::printf("%-10s %5zu %10.0f - %-9.0f %15.3f %12.3f", family.c_str(), n, lo, hi, std::exp(log_sum / n), min_ratio);
      if (family == "metaworld") std::printf("   slowest %.1fx Meta-World's ~450 steps/s on one core", lo / 450.0);
      std::printf("\n");
    }
    if (!csv.empty()) {
      std::ofstream out(csv);
      out << "task,task_steps_per_s,bare_steps_per_s,ratio,reset_ms,physics_faults\n";
      for (const Row& r : rows)
        out << r.task << ',' << r.task_rate << ',' << r.bare_rate << ',' << r.task_rate / r.bare_rate << ','
            << r.reset_ms << ',' << r.faults << '\n';
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lwm_bench: %s\n", e.what());
    return 1;
  }
}
