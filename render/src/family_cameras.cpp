// The named cameras of each task family (lwm/render.hpp), placed for each family's scene layout:
// Meta-World's table centred at (0, 0.6, 0) with the Sawyer at y = 0 (assets/scenes/metaworld/),
// robosuite's table top near z = 0.8 with the Panda on the -x side (assets/scenes/robosuite/).
#include <lwm/render.hpp>

#include <lwm/error.hpp>

namespace lwm {

namespace {

Camera cam(const char* name, Vec3 eye, Vec3 target, Vec3 up = Vec3::UnitZ(), double fov = 45.0) {
  return Camera{name, eye, target, up, fov};
}

}  // namespace

std::vector<Camera> family_cameras(const std::string& family) {
  if (family == "metaworld") {
    const Vec3 table(0.0, 0.6, 0.1);
    return {cam("corner", {1.0, 0.0, 0.75}, table), cam("corner2", {-1.0, 0.0, 0.75}, table),
            cam("corner3", {0.9, 1.35, 0.6}, table), cam("topview", {0.0, 0.6, 1.5}, {0.0, 0.6, 0.0}, Vec3::UnitY()),
            cam("front", {0.0, 1.55, 0.55}, {0.0, 0.55, 0.15})};
  }
  if (family == "robosuite") {
    const Vec3 table(0.0, 0.0, 0.85);
    return {cam("frontview", {1.6, 0.0, 1.45}, table), cam("sideview", {0.0, -1.5, 1.3}, table),
            cam("birdview", {0.0, 0.0, 2.6}, {0.0, 0.0, 0.8}, Vec3::UnitX()),
            cam("agentview", {-1.15, 0.0, 1.65}, {0.1, 0.0, 0.85})};
  }
  if (family == "kitchen") return {cam("default", {-1.2, -0.9, 2.7}, {0.0, 0.6, 1.7})};
  return {cam("default", {1.2, -1.2, 1.2}, {0.0, 0.3, 0.2})};
}

Camera family_camera(const std::string& family, const std::string& name) {
  std::string known;
  for (const Camera& c : family_cameras(family)) {
    if (c.name == name) return c;
    known += (known.empty() ? "" : ", ") + c.name;
  }
  throw Error("no camera \"" + name + "\" for task family " + family + " (known: " + known + ")");
}

}  // namespace lwm
