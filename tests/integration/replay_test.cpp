// Replays (lwm/replay.hpp, docs/replay-format.md) as `lwm run --record` writes them and
// `lwm view` reads them: what they hold, how large they are, and the errors for bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <lwm/error.hpp>
#include <lwm/replay.hpp>

#include "support/cli.hpp"

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using nlohmann::json;
using namespace lwm_test;

namespace {

/// One recorded run of metaworld/pick-place, shared by the tests below.
const fs::path& recorded_run() {
  static const fs::path dir = [] {
    fs::path d = scratch_dir("replay", "pick-place");
    Cmd c = run_lwm("run --task metaworld/pick-place --episodes 2 --record --quiet --out " + d.string());
    EXPECT_EQ(c.rc, 0) << c.out;
    return d;
  }();
  return dir;
}

int body_index(const lwm::Replay& r, const std::string& role) {
  for (std::size_t b = 0; b < r.bodies.size(); ++b)
    if (r.bodies[b].role == role) return static_cast<int>(b);
  return -1;
}

}  // namespace

TEST(Replay, RecordWritesOneReplayPerEpisodeThatMatchesTheResult) {
  const fs::path& dir = recorded_run();
  const json result = read_json(dir / "result.json");
  const std::vector<fs::path> files = lwm::replay_files(dir);
  ASSERT_EQ(files.size(), result["episodes"].size());
  for (std::size_t e = 0; e < files.size(); ++e) {
    SCOPED_TRACE(files[e].string());
    const json& ep = result["episodes"][e];
    const lwm::Replay r = lwm::read_replay(files[e]);
    EXPECT_EQ(files[e].filename(), lwm::replay_file_name(r));
    EXPECT_EQ(r.task, "metaworld/pick-place");
    EXPECT_EQ(r.source, "planner");
    EXPECT_EQ(r.episode, ep["index"].get<int>());
    EXPECT_EQ(r.status, ep["status"].get<std::string>());
    EXPECT_EQ(r.success, ep["success"].get<bool>());
    EXPECT_EQ(r.length, ep["length"].get<int>());
    EXPECT_NEAR(r.ret, ep["return"].get<double>(), 1e-3);
    // The executed tool-centre-point path, step by step (result.json rounds to 0.1 mm).
    const json& executed = ep["executed"];
    ASSERT_EQ(r.ee.size(), executed.size());
    ASSERT_EQ(r.poses.size(), executed.size());
    for (std::size_t k = 0; k < r.ee.size(); ++k)
      for (int i = 0; i < 3; ++i) ASSERT_NEAR(r.ee[k][i], executed[k][i].get<double>(), 1e-4) << "step " << k;
    // Every body's pose is there at every step; the hand's follows the tool-centre point.
    const int hand = body_index(r, "gripper"), puck = body_index(r, "object");
    ASSERT_GE(hand, 0);
    ASSERT_GE(puck, 0);
    EXPECT_GE(body_index(r, "robot"), 0);
    EXPECT_GE(body_index(r, "static"), 0);
    EXPECT_EQ(r.bodies[static_cast<std::size_t>(puck)].name, "puck");
    for (std::size_t k = 0; k < r.poses.size(); ++k) {
      ASSERT_EQ(r.poses[k].size(), r.bodies.size());
      EXPECT_LT((r.poses[k][static_cast<std::size_t>(hand)].pos - r.ee[k]).norm(), 0.25) << "step " << k;
    }
    // The plan the episode followed, and the success step when it succeeded.
    ASSERT_FALSE(r.plans.empty());
    EXPECT_EQ(r.plans[0].step, 0);
    EXPECT_EQ(static_cast<int>(r.plans[0].substates.size()), ep["substates"].get<int>());
    EXPECT_EQ(static_cast<int>(r.plans[0].waypoints.size()), ep["waypoints"].get<int>());
    if (r.success) EXPECT_EQ(r.success_step, r.length);  // episodes end at their first success
    else EXPECT_EQ(r.success_step, -1);
  }
}

TEST(Replay, A500StepMetaWorldEpisodeTakesAtMostAMegabyte) {
  const fs::path d = scratch_dir("replay", "long");
  // The episode runs to the horizon (500 steps) instead of ending at its first success.
  Cmd c = run_lwm("run --task metaworld/pick-place --episodes 1 --record --quiet --set run.terminate_on_success=false --out " +
                  d.string());
  ASSERT_EQ(c.rc, 0) << c.out;
  const fs::path file = d / "replays" / "episode-0000.lwmr";
  const lwm::Replay r = lwm::read_replay(file);
  ASSERT_EQ(r.length, 500);
  const auto bytes = fs::file_size(file);
  RecordProperty("replay_bytes", std::to_string(bytes));
  std::printf("a 500-step metaworld/pick-place replay: %ju bytes, %zu bodies\n", static_cast<std::uintmax_t>(bytes),
              r.bodies.size());
  EXPECT_LE(bytes, 1'000'000u);
}

TEST(Replay, AFolderWithoutReplaysIsAClearErrorAndViewWritesNothing) {
  const fs::path d = scratch_dir("replay", "none");
  ASSERT_EQ(run_lwm("run --task metaworld/reach --episodes 1 --quiet --out " + d.string()).rc, 0);
  Cmd v = run_lwm("view " + d.string());
  EXPECT_NE(v.rc, 0);
  EXPECT_NE(v.out.find("has no replays"), std::string::npos) << v.out;
  EXPECT_NE(v.out.find("lwm run --record"), std::string::npos) << v.out;
  EXPECT_FALSE(fs::exists(d / "view.html"));
  Cmd missing = run_lwm("view " + (d / "no-such-folder").string());
  EXPECT_NE(missing.rc, 0);
  EXPECT_NE(missing.out.find("no result folder"), std::string::npos) << missing.out;
}

TEST(Replay, ATruncatedOrForeignReplayIsAClearErrorAndViewWritesNothing) {
  const fs::path d = scratch_dir("replay", "truncated");
  fs::create_directories(d / "replays");
  const fs::path good = recorded_run() / "replays" / "episode-0000.lwmr";
  const std::string bytes = read_text(good);
  const fs::path cut = d / "replays" / "episode-0000.lwmr";
  for (std::size_t keep : {bytes.size() - 1, bytes.size() / 2, std::size_t{100}, std::size_t{10}}) {
    std::ofstream(cut, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(keep));
    try {
      lwm::read_replay(cut);
      ADD_FAILURE() << "a replay cut to " << keep << " bytes was read";
    } catch (const lwm::Error& e) {
      EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
    }
  }
  Cmd v = run_lwm("view " + d.string());
  EXPECT_NE(v.rc, 0);
  EXPECT_NE(v.out.find("truncated"), std::string::npos) << v.out;
  EXPECT_FALSE(fs::exists(d / "view.html"));

  std::ofstream(cut, std::ios::binary | std::ios::trunc) << "{\"not\": \"a replay\"}";
  try {
    lwm::read_replay(cut);
    ADD_FAILURE() << "a JSON file was read as a replay";
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("not an lwm replay"), std::string::npos) << e.what();
  }
}

TEST(Replay, ViewWritesOneSelfContainedPage) {
  const fs::path& dir = recorded_run();
  Cmd v = run_lwm("view " + dir.string());
  ASSERT_EQ(v.rc, 0) << v.out;
  const std::string page = read_text(dir / "view.html");
  EXPECT_NE(page.find("THREE.OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("episode-0001.lwmr"), std::string::npos);
  // Nothing is fetched: no script or stylesheet comes from elsewhere.
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("/*LWM:"), std::string::npos);
}
