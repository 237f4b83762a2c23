// The offscreen renderer (lwm/render.hpp) on a recorded metaworld/pick-place episode, and
// `lwm render` writing videos and PNG frames with ffmpeg.
#include <gtest/gtest.h>

#include <lwm/error.hpp>
#include <lwm/render.hpp>
#include <lwm/replay.hpp>

#include "support/cli.hpp"

#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;
using namespace lwm_test;

namespace {

const fs::path& recorded_run() {
  static const fs::path dir = [] {
    fs::path d = scratch_dir("render", "pick-place");
    Cmd c = run_lwm("run --task metaworld/pick-place --episodes 1 --record --quiet --out " + d.string());
    EXPECT_EQ(c.rc, 0) << c.out;
    return d;
  }();
  return dir;
}

lwm::Replay replay() { return lwm::read_replay(recorded_run() / "replays" / "episode-0000.lwmr"); }

/// Whether the pixel's colour is `rgba` under some shading: the same proportions of r, g and b.
bool same_hue(const std::uint8_t* px, const std::array<float, 4>& rgba) {
  const double s = px[0] + px[1] + px[2], t = rgba[0] + rgba[1] + rgba[2];
  if (s < 40) return false;
  for (int i = 0; i < 3; ++i)
    if (std::abs(px[i] / s - rgba[i] / t) > 0.05) return false;
  return true;
}

}  // namespace

TEST(SceneRenderer, TheObjectHasItsColourWhereItsPositionProjects) {
  const lwm::Replay r = replay();
  std::size_t puck = 0;
  while (puck < r.bodies.size() && r.bodies[puck].name != "puck") ++puck;
  ASSERT_LT(puck, r.bodies.size());
  lwm::SceneRenderer renderer;
  EXPECT_EQ(renderer.width(), 640);
  EXPECT_EQ(renderer.height(), 480);
  for (const lwm::Camera& camera : lwm::family_cameras("metaworld")) {
    SCOPED_TRACE(camera.name);
    const lwm::Image img = renderer.render(r.bodies, r.poses[0], camera);
    ASSERT_EQ(img.rgb.size(), 640u * 480u * 3u);
    const Eigen::Vector2d p = renderer.project(camera, r.poses[0][puck].pos);
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    ASSERT_TRUE(x >= 0 && x < img.width && y >= 0 && y < img.height) << p.transpose();
    const std::uint8_t* px = img.at(x, y);
    EXPECT_TRUE(same_hue(px, r.bodies[puck].rgba))
        << "pixel (" << x << ", " << y << ") is " << int(px[0]) << " " << int(px[1]) << " " << int(px[2]);
  }
}

TEST(SceneRenderer, TwoFramesOfAMovingArmDiffer) {
  const lwm::Replay r = replay();
  std::size_t far = 0;
  for (std::size_t k = 0; k < r.ee.size(); ++k)
    if ((r.ee[k] - r.ee[0]).norm() > (r.ee[far] - r.ee[0]).norm()) far = k;
  ASSERT_GT((r.ee[far] - r.ee[0]).norm(), 0.05);
  lwm::SceneRenderer renderer;
  const lwm::Camera camera = lwm::family_camera("metaworld", "front");
  const lwm::Image a = renderer.render(r.bodies, r.poses[0], camera), b = renderer.render(r.bodies, r.poses[far], camera);
  const lwm::Image again = renderer.render(r.bodies, r.poses[0], camera);
  EXPECT_EQ(a.rgb, again.rgb);  // the same poses draw the same picture
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3)
    if (a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2]) ++changed;
  EXPECT_GT(changed, 1000u);
}

TEST(SceneRenderer, BadSizesAndCamerasAreClearErrors) {
  EXPECT_THROW(lwm::SceneRenderer(0, 480), lwm::Error);
  try {
    lwm::family_camera("metaworld", "nowhere");
    ADD_FAILURE() << "an unknown camera was found";
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("corner"), std::string::npos) << e.what();
  }
}

TEST(RenderCommand, WritesAVideoAndPngFrames) {
  const fs::path& run = recorded_run();
  const lwm::Replay r = replay();
  const fs::path out = scratch_dir("render", "out");
  Cmd v = run_lwm("render " + run.string() + " --episode 0 --size 320x240 --out " + (out / "ep.mp4").string());
  ASSERT_EQ(v.rc, 0) << v.out;
  EXPECT_GT(fs::file_size(out / "ep.mp4"), 1000u);
  Cmd p = run_lwm("render " + run.string() + " --episode 0 --size 160x120 --camera topview --png " +
                  (out / "frames").string());
  ASSERT_EQ(p.rc, 0) << p.out;
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(out / "frames")) n += e.path().extension() == ".png";
  EXPECT_EQ(n, r.poses.size());
  EXPECT_TRUE(fs::exists(out / "frames" / "frame-0000.png"));
  // Bad input: an episode without a replay, a taken frame folder, a bad size; nothing written.
  Cmd none = run_lwm("render " + run.string() + " --episode 7 --out " + (out / "no.mp4").string());
  EXPECT_NE(none.rc, 0);
  EXPECT_NE(none.out.find("no replay of episode 7"), std::string::npos) << none.out;
  EXPECT_FALSE(fs::exists(out / "no.mp4"));
  Cmd taken = run_lwm("render " + run.string() + " --episode 0 --png " + (out / "frames").string());
  EXPECT_NE(taken.rc, 0);
  EXPECT_NE(taken.out.find("not empty"), std::string::npos) << taken.out;
  Cmd size = run_lwm("render " + run.string() + " --episode 0 --size 33x10 --out " + (out / "bad.mp4").string());
  EXPECT_NE(size.rc, 0);
  EXPECT_NE(size.out.find("--size"), std::string::npos) << size.out;
  EXPECT_FALSE(fs::exists(out / "bad.mp4"));
}
