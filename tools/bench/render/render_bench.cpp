// Frames per second of the offscreen renderer (lwm/render.hpp): metaworld/pick-place drawn from
// its default camera while the arm moves, at the default size (640x480) and at env.render()'s
// (480x480). Run: build/tools/bench/render/lwm_bench_render [frames]
#include <lwm/physics.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/render.hpp>
#include <lwm/replay.hpp>
#include <lwm/task.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 200;
  lwm::PluginHost host({LWM_PLUGIN_DIR});
  auto family = host.create<lwm::TaskFamily>("family", "metaworld");
  std::unique_ptr<lwm::Task> task = family->make_task("pick-place");
  task->reset(1);
  const std::vector<lwm::ReplayBody> bodies = lwm::replay_bodies(*task);
  // The poses of a moving arm: `frames` steps of a constant action.
  std::vector<std::vector<lwm::Pose>> poses;
  lwm::Action a = lwm::Action::Zero(task->spec().action_low.size());
  a[0] = 0.5;
  a[2] = 0.3;
  for (int k = 0; k < frames; ++k) {
    task->step(a);
    std::vector<lwm::Pose> p;
    for (int id = 0; id < task->physics()->body_count(); ++id) p.push_back(task->physics()->body_pose(id));
    poses.push_back(std::move(p));
  }
  const lwm::Camera camera = lwm::family_cameras("metaworld").front();
  std::printf("offscreen rendering (OSMesa), metaworld/pick-place, %zu bodies, camera %s, %d frames\n",
              bodies.size(), camera.name.c_str(), frames);
  for (auto [w, h] : {std::pair{lwm::SceneRenderer::kDefaultWidth, lwm::SceneRenderer::kDefaultHeight}, std::pair{480, 480}}) {
    lwm::SceneRenderer r(w, h);
    r.render(bodies, poses[0], camera);  // the first frame builds the meshes
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t checksum = 0;
    for (int k = 0; k < frames; ++k) checksum += r.render(bodies, poses[static_cast<std::size_t>(k)], camera).rgb[0];
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("  %4dx%-4d %7.1f frames/s  (%.2f ms a frame; checksum %zu)\n", w, h, frames / s, 1000 * s / frames,
                checksum);
  }
}
