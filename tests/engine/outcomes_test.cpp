// The outcome enums (lwm/outcomes.hpp): every value has its own written name, the names are the
// ones result.json and status.json have always held, and outcome_from_string reads them back.
#include <lwm/outcomes.hpp>

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

template <class Outcome>
void expect_round_trip(const std::vector<Outcome>& all, const std::vector<std::string>& names) {
  ASSERT_EQ(all.size(), names.size());
  std::set<std::string> seen;
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(to_string(all[i]), names[i]);
    std::ostringstream printed;
    printed << all[i];
    EXPECT_EQ(printed.str(), names[i]);
    EXPECT_EQ(lwm::outcome_from_string<Outcome>(names[i]), all[i]);
    seen.insert(names[i]);
  }
  EXPECT_EQ(seen.size(), names.size()) << "names are unique";
  EXPECT_FALSE(lwm::outcome_from_string<Outcome>("no such outcome").has_value());
  EXPECT_FALSE(lwm::outcome_from_string<Outcome>("").has_value());
}

TEST(Outcomes, EpisodeStatusNames) {
  using S = lwm::EpisodeStatus;
  expect_round_trip<S>({S::success, S::failure, S::program_error, S::physics_fault, S::stage_error},
                       {"success", "failure", "program_error", "physics_fault", "stage_error"});
}

TEST(Outcomes, FeedbackKindNames) {
  using K = lwm::FeedbackKind;
  expect_round_trip<K>({K::collision, K::stall, K::jam, K::lost_object, K::program},
                       {"collision", "stall", "jam", "lost_object", "program"});
}

TEST(Outcomes, PathPlanStatusNames) {
  using S = lwm::PathPlanStatus;
  expect_round_trip<S>({S::not_run, S::unknown, S::invalid_start, S::invalid_goal, S::unrecognized_goal_type,
                        S::timeout, S::approximate_solution, S::exact_solution, S::crash},
                       {"Not run", "Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type",
                        "Timeout", "Approximate solution", "Exact solution", "Crash"});
}

TEST(Outcomes, UnitStatusNames) {
  using S = lwm::UnitStatus;
  expect_round_trip<S>({S::done, S::skipped, S::failed, S::crashed, S::timed_out},
                       {"done", "skipped", "failed", "crashed", "timed_out"});
}

TEST(Outcomes, AValueOutsideTheEnumIsABug) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(to_string(static_cast<lwm::UnitStatus>(42)), "outcomes\\.cpp:[0-9]+: LWM_DEMAND\\(.*\\) failed");
}

}  // namespace
