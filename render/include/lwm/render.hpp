#pragma once
// Offscreen rendering of a replay's scene description (lwm/replay.hpp: bodies and their poses)
// on Mesa's OSMesa (llvmpipe, in software): no window, no display, no GPU. It draws what the
// browser viewer (tools/viewer/viewer.js) draws: each body's shapes in its colour.
#include <lwm/replay.hpp>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lwm {

struct Camera {
  std::string name;
  Vec3 eye{1.0, -1.0, 1.0};
  Vec3 target = Vec3::Zero();
  Vec3 up = Vec3::UnitZ();
  double fov_y_deg = 45.0;  ///< vertical field of view
};

/// An RGB image, rows from the top, 3 bytes a pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  const std::uint8_t* at(int x, int y) const { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
};

/// The cameras of a task family (Meta-World: corner, corner2, corner3, topview, front; robosuite:
/// frontview, sideview, birdview, agentview; others: default), the first being the default.
std::vector<Camera> family_cameras(const std::string& family);
/// A family's camera by name; lwm::Error listing the names for an unknown one.
Camera family_camera(const std::string& family, const std::string& name);

class SceneRenderer {
 public:
  static constexpr int kDefaultWidth = 640, kDefaultHeight = 480;
  /// Throws lwm::Error when OSMesa cannot make a context of that size.
  SceneRenderer(int width = kDefaultWidth, int height = kDefaultHeight);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  int width() const;
  int height() const;
  /// Draws `bodies` at `poses` (one per body, world frame) seen from `camera`.
  Image render(const std::vector<ReplayBody>& bodies, const std::vector<Pose>& poses, const Camera& camera);
  /// The pixel (x right, y down, from the top-left corner) where world point `p` appears.
  Eigen::Vector2d project(const Camera& camera, const Vec3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lwm
