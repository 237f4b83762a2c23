// env.render() for Python (python/lwm/env.py): the task's bodies at their current poses, drawn by
// the offscreen renderer (lwm/render.hpp) from one of the family's named cameras.
#include "env_render.hpp"

#include <lwm/physics.hpp>
#include <lwm/render.hpp>
#include <lwm/replay.hpp>

#include <pybind11/stl.h>

#include <cstring>
#include <memory>

namespace lwm::py {

namespace {

/// One renderer per thread, remade when the size changes (an OSMesa context is not cheap).
SceneRenderer& renderer(int width, int height) {
  thread_local std::unique_ptr<SceneRenderer> r;
  if (!r || r->width() != width || r->height() != height) {
    r.reset();
    r = std::make_unique<SceneRenderer>(width, height);
  }
  return *r;
}

pyb::array_t<std::uint8_t> render_env(EnvCore& e, const std::string& camera, int width, int height) {
  const Task& task = e.task();
  const PhysicsWorld* world = task.physics();
  if (world == nullptr) throw Error(e.name() + " has no physics world to render");
  const Camera cam = family_camera(task.spec().family, camera);
  Image img;
  {
    pyb::gil_scoped_release nogil;
    const std::vector<ReplayBody> bodies = replay_bodies(task);
    std::vector<Pose> poses;
    for (int id = 0; id < world->body_count(); ++id) poses.push_back(world->body_pose(id));
    img = renderer(width, height).render(bodies, poses, cam);
  }
  pyb::array_t<std::uint8_t> out({img.height, img.width, 3});
  std::memcpy(out.mutable_data(), img.rgb.data(), img.rgb.size());
  return out;
}

}  // namespace

void bind_render(pyb::module_& m) {
  m.def("render", &render_env, pyb::arg("env"), pyb::arg("camera"), pyb::arg("width"), pyb::arg("height"),
        "An H x W x 3 uint8 image of the environment from a named camera of its family.");
  m.def("cameras", [](const std::string& family) {
    std::vector<std::string> names;
    for (const Camera& c : family_cameras(family)) names.push_back(c.name);
    return names;
  }, pyb::arg("family"), "The named cameras of a task family, the default first.");
}

}  // namespace lwm::py
