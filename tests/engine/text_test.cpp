// The small texts of engine/include/lwm/text.hpp and unknown_task_error (lwm/error.hpp): these
// strings reach LLM prompts, feedback and the replay caches keyed on them, so their exact bytes
// are the contract.
#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using lwm::Vec3;

TEST(Text, SplitNamesTrimsAndDropsEmptyEntries) {
  EXPECT_EQ(lwm::split_names(""), std::vector<std::string>{});
  EXPECT_EQ(lwm::split_names(" a, b,,\tc ,"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(lwm::split_names("right pad"), std::vector<std::string>{"right pad"});
}

TEST(Text, ShortNumbersHideRoundingNoise) {
  EXPECT_EQ(lwm::fmt(0.25), "0.25");
  EXPECT_EQ(lwm::fmt(1.0 / 3.0), "0.333333");
  EXPECT_EQ(lwm::fmt(1.5e-5), "1.5e-05");
  EXPECT_EQ(lwm::fmt(5e-10), "0");
  EXPECT_EQ(lwm::fmt(-0.0), "0");
  EXPECT_EQ(lwm::fmt(Vec3(0.1 + 0.2, -1e-17, 80)), "(0.3, 0, 80)");
}

TEST(Text, FixedNumbersRoundToZeroWithoutASign) {
  EXPECT_EQ(lwm::fmt(0.12345, 3), "0.123");
  EXPECT_EQ(lwm::fmt(-0.0002, 3), "0.000");
  EXPECT_EQ(lwm::fmt(-0.0006, 3), "-0.001");
  EXPECT_EQ(lwm::fmt(2.4, 0), "2");
  EXPECT_EQ(lwm::fmt(-0.4, 0), "0");
  EXPECT_EQ(lwm::fmt(0.875, 2), "0.88");
  EXPECT_EQ(lwm::fmt(Vec3(0.0196, -0.0001, 0.175), 3), "(0.020, 0.000, 0.175)");
}

TEST(Text, FmtFixedWritesWhatTheStreamWrites) {
  EXPECT_EQ(lwm::fmt_fixed(0.12345, 3), "0.123");
  EXPECT_EQ(lwm::fmt_fixed(-0.0002, 3), "-0.000");
  EXPECT_EQ(lwm::fmt_fixed(-0.0, 3), "-0.000");
  EXPECT_EQ(lwm::fmt_fixed(Vec3(0.0196, -0.0001, 0.175), 3), "(0.020, -0.000, 0.175)");
}

TEST(Text, IntervalsAndRangesAsTheTaskTextsWriteThem) {
  EXPECT_EQ(lwm::fmt_interval(-0.1, 0.1), "[-0.1, 0.1]");
  EXPECT_EQ(lwm::fmt_interval(0.0, 0.1 + 0.2), "[0, 0.3]");
  const lwm::Box b{{-0.1, 0.6, 0.02}, {0.1, 0.7, 0.3}};
  EXPECT_EQ(lwm::fmt_ranges(b, "xy"), "x in [-0.1, 0.1], y in [0.6, 0.7]");
  EXPECT_EQ(lwm::fmt_ranges(b, "xyz"), "x in [-0.1, 0.1], y in [0.6, 0.7], z in [0.02, 0.3]");
  EXPECT_EQ(lwm::fmt_ranges(b, "z"), "z in [0.02, 0.3]");
  EXPECT_EQ(lwm::fmt_ranges(b, ""), "");
}

TEST(Text, UnknownTaskErrorNamesTheFamilyTheHintAndTheKnownTasks) {
  const std::vector<std::string> known{"reach", "push", "pick-place"};
  EXPECT_STREQ(lwm::unknown_task_error("metaworld", "reahc", known).what(),
               "metaworld: no task 'reahc' (did you mean 'reach'?); known: reach, push, pick-place");
  EXPECT_STREQ(lwm::unknown_task_error("metaworld", "something-else", known).what(),
               "metaworld: no task 'something-else'; known: reach, push, pick-place");
}
