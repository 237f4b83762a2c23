// Fuzz target: the scene XML loader and the URDF loader (engine/src/scene_loader.cpp,
// urdf_loader.cpp). The input is one file, read by load_scene and by load_urdf (the root element
// says which one accepts it). It sits in a folder beside links to the shipped scene files, so
// <include file="sawyer_table.xml"/> and <robot urdf="robots/sawyer.urdf"/> reach real files. A
// file either loads or is refused with lwm::ConfigError; what loads must be usable by the
// physics: finite numbers, unit quaternions and axes, sizes > 0, parents before children.
#include "fuzz_support.hpp"

#include <lwm/error.hpp>
#include <lwm/scene.hpp>

#include <cmath>
#include <set>

using namespace lwm;

namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

void check_pose(const Pose& p) {
  fuzz::require(finite(p.pos), "a finite position");
  fuzz::require(p.rot.coeffs().allFinite() && std::abs(p.rot.norm() - 1.0) < 1e-6,
                "a unit quaternion");
}

void check_body(const Body& b) {
  check_pose(b.pose);
  check_pose(b.inertial);
  fuzz::require(std::isfinite(b.mass) && b.mass >= 0, "a mass finite and >= 0");
  fuzz::require(finite(b.inertia) && (b.inertia.array() >= 0).all(), "inertia finite and >= 0");
  const Joint& j = b.joint;
  fuzz::require(finite(j.axis) && std::abs(j.axis.norm() - 1.0) < 1e-6, "a unit joint axis");
  for (double v : {j.lower, j.upper, j.damping, j.stiffness, j.spring_ref, j.friction, j.max_velocity,
                   j.max_effort, j.mimic_multiplier, j.mimic_offset})
    fuzz::require(std::isfinite(v), "finite joint numbers");
  fuzz::require(!j.limited || j.lower <= j.upper, "joint limits in order");
  fuzz::require(j.type == Joint::Type::fixed || b.mass > 0, "a moving body has a mass");
  for (const Shape& s : b.shapes) {
    check_pose(s.pose);
    fuzz::require(finite(s.size) && s.size.x() > 0 && (s.size.array() >= 0).all(), "shape sizes > 0");
    fuzz::require(std::isfinite(s.friction) && s.friction >= 0, "friction finite and >= 0");
  }
  for (const Site& s : b.sites) fuzz::require(finite(s.pos), "a finite site");
}

// Parents come before their children; names are unique.
void check_order(const std::vector<Body>& bodies, std::set<std::string>& seen) {
  for (const Body& b : bodies) {
    check_body(b);
    fuzz::require(b.parent.empty() || seen.count(b.parent) != 0, "parents before children");
    fuzz::require(seen.insert(b.name).second, "unique body names");
  }
}

const std::filesystem::path& input_file() {
  static const std::filesystem::path file = [] {
    const std::filesystem::path dir = fuzz::scratch() / "scenes";
    std::filesystem::create_directories(dir);
    for (const auto& family : std::filesystem::directory_iterator(LWM_FUZZ_ASSET_DIR "/scenes"))
      for (const auto& f : std::filesystem::directory_iterator(family.path())) {
        std::error_code ec;  // a name shipped twice: the first one
        std::filesystem::create_symlink(f.path(), dir / f.path().filename(), ec);
      }
    return dir / "input.xml";
  }();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path& file = input_file();
  fuzz::write_input(file, data, size);
  try {
    const SceneDesc scene = load_scene(file, LWM_FUZZ_ASSET_DIR);
    fuzz::require(scene.gravity.allFinite(), "finite gravity");
    std::set<std::string> seen;
    check_order(scene.bodies, seen);
    for (const RobotRef& r : scene.robots) {
      check_pose(r.base);
      fuzz::require(!r.links.empty() && r.links.front().parent.empty(), "a robot's base link first");
      std::set<std::string> links;
      check_order(r.links, links);
    }
  } catch (const ConfigError&) {
  }
  try {
    const std::vector<Body> links = load_urdf(file);
    fuzz::require(!links.empty() && links.front().parent.empty(), "the base link first");
    std::set<std::string> seen;
    check_order(links, seen);
  } catch (const ConfigError&) {
  }
  return 0;
}
