// LWM_DEMAND (lwm/demand.hpp): a broken invariant aborts with the file, the line and the
// condition, in this Release build too (no NDEBUG dependence).
#include <lwm/demand.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

int checked_half(int even) {
  LWM_DEMAND(even % 2 == 0);
  return even / 2;
}

TEST(Demand, AHoldingConditionPassesThrough) {
  EXPECT_EQ(checked_half(8), 4);
  int evaluated = 0;
  LWM_DEMAND(++evaluated == 1);
  EXPECT_EQ(evaluated, 1) << "the condition is evaluated exactly once";
}

TEST(Demand, ABrokenConditionAbortsNamingFileLineAndCondition) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const int line = __LINE__ + 1;
  auto broken = [] { LWM_DEMAND(1 + 1 == 3); };
  EXPECT_DEATH(broken(), "demand_test\\.cpp:" + std::to_string(line) + ": LWM_DEMAND\\(1 \\+ 1 == 3\\) failed");
  EXPECT_DEATH(checked_half(3), "demand_test\\.cpp:[0-9]+: LWM_DEMAND\\(even % 2 == 0\\) failed");
}

}  // namespace
