// The upsampler's contract (lwm::Upsampled, engine/include/lwm/stage.hpp): what
// upsample_contract_breach accepts and refuses, and upsample_checked naming the plugin that broke
// it (tests/test_plugins/off_waypoints.cpp) or, for a stage compiled into the program, the stage.
#include <lwm/episode_runner.hpp>
#include <lwm/error.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

lwm::Upsampled plan(std::vector<int> waypoint_of) {
  lwm::Upsampled p;
  p.substates.resize(waypoint_of.size());
  p.waypoint_of = std::move(waypoint_of);
  return p;
}

std::string breach(std::vector<int> waypoint_of, std::size_t waypoints) {
  return lwm::upsample_contract_breach(plan(std::move(waypoint_of)), waypoints);
}

lwm::Trajectory waypoints(std::size_t n) {
  lwm::Trajectory w(n);
  for (std::size_t k = 0; k < n; ++k) w[k].ee = lwm::Vec3(0.01 * static_cast<double>(k), 0, 0);
  return w;
}

}  // namespace

TEST(UpsampleContract, AcceptsPlansThatSayWhereEachSubstateBelongs) {
  EXPECT_EQ(breach({}, 0), "");
  EXPECT_EQ(breach({0}, 1), "");
  EXPECT_EQ(breach({0, 1, 1, 2}, 3), "");
  EXPECT_EQ(breach({0, 0, 2, 2}, 3), "") << "a smoothing upsampler may skip a waypoint it cuts past";
}

TEST(UpsampleContract, NamesTheFirstBreach) {
  lwm::Upsampled sizes = plan({0, 1});
  sizes.substates.resize(3);
  EXPECT_EQ(lwm::upsample_contract_breach(sizes, 2), "it returned 3 sub-states but 2 waypoint indices");
  EXPECT_EQ(breach({}, 2), "it returned no sub-states for 2 waypoints");
  EXPECT_EQ(breach({0}, 0), "it returned 1 sub-state for no waypoints");
  EXPECT_EQ(breach({1, 1}, 2), "its first sub-state heads for waypoint 1, not 0");
  EXPECT_EQ(breach({0, 3, 2}, 3), "sub-state 1 heads for waypoint 3 of 3");
  EXPECT_EQ(breach({0, -1, 2}, 3), "sub-state 1 heads for waypoint -1 of 3");
  EXPECT_EQ(breach({0, 2, 1, 2}, 3), "sub-state 2 heads for waypoint 1 after sub-state 1 headed for waypoint 2");
  EXPECT_EQ(breach({0, 1, 1}, 3), "its last sub-state heads for waypoint 1, not the last one (2)");
}

TEST(UpsampleContract, TheEngineNamesThePluginThatBreaksIt) {
  lwm::PluginHost host({LWM_TEST_PLUGIN_DIR});
  auto off = host.create<lwm::Upsampler>("upsample", "off_waypoints");
  try {
    lwm::upsample_checked(off, waypoints(4));
    FAIL() << "a broken contract went through";
  } catch (const lwm::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("plugin upsample/off_waypoints ("), std::string::npos) << m;
    EXPECT_NE(m.find("lwm_upsample_off_waypoints.so) broke the upsampler's contract"), std::string::npos) << m;
    EXPECT_NE(m.find("on 4 waypoints: it returned 4 sub-states but 0 waypoint indices. This is a bug of the plugin"),
              std::string::npos)
        << m;
  }
}

TEST(UpsampleContract, AStageCompiledIntoTheProgramIsNamedAsTheStage) {
  struct Forgetful : lwm::Upsampler {
    lwm::Upsampled upsample(const lwm::Trajectory& w) const override { return {w, std::vector<int>(w.size(), 0)}; }
  };
  auto up = std::make_shared<Forgetful>();
  EXPECT_NO_THROW(lwm::upsample_checked(up, waypoints(1)));
  try {
    lwm::upsample_checked(up, waypoints(2));
    FAIL() << "a broken contract went through";
  } catch (const lwm::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "the upsample stage broke the upsampler's contract (Upsampled, engine/include/lwm/stage.hpp) on 2 "
              "waypoints: its last sub-state heads for waypoint 0, not the last one (1). This is a bug of the stage: "
              "feedback and replanning cannot use its plan");
  }
}
