// The written names of the outcome enums (lwm/outcomes.hpp), one table per enum in its order.
#include <lwm/demand.hpp>
#include <lwm/outcomes.hpp>

#include <array>
#include <cstddef>
#include <ostream>

namespace lwm {

namespace {

template <class Outcome>
struct Names;

template <>
struct Names<EpisodeStatus> {
  static constexpr std::array<std::string_view, 5> table = {"success", "failure", "program_error",
                                                            "physics_fault", "stage_error"};
};
template <>
struct Names<FeedbackKind> {
  static constexpr std::array<std::string_view, 5> table = {"collision", "stall", "jam", "lost_object", "program"};
};
template <>
struct Names<PathPlanStatus> {
  static constexpr std::array<std::string_view, 9> table = {
      "Not run", "Unknown status",       "Invalid start",  "Invalid goal", "Unrecognized goal type",
      "Timeout", "Approximate solution", "Exact solution", "Crash"};
};
template <>
struct Names<UnitStatus> {
  static constexpr std::array<std::string_view, 5> table = {"done", "skipped", "failed", "crashed", "timed_out"};
};

template <class Outcome>
std::string_view name_of(Outcome o) {
  const auto i = static_cast<std::size_t>(o);
  LWM_DEMAND(i < Names<Outcome>::table.size());
  return Names<Outcome>::table[i];
}

}  // namespace

std::string_view to_string(EpisodeStatus s) { return name_of(s); }
std::string_view to_string(FeedbackKind k) { return name_of(k); }
std::string_view to_string(PathPlanStatus s) { return name_of(s); }
std::string_view to_string(UnitStatus s) { return name_of(s); }

std::ostream& operator<<(std::ostream& out, EpisodeStatus s) { return out << name_of(s); }
std::ostream& operator<<(std::ostream& out, FeedbackKind k) { return out << name_of(k); }
std::ostream& operator<<(std::ostream& out, PathPlanStatus s) { return out << name_of(s); }
std::ostream& operator<<(std::ostream& out, UnitStatus s) { return out << name_of(s); }

template <class Outcome>
std::optional<Outcome> outcome_from_string(std::string_view text) {
  const auto& table = Names<Outcome>::table;
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i] == text) return static_cast<Outcome>(i);
  return std::nullopt;
}

template std::optional<EpisodeStatus> outcome_from_string<EpisodeStatus>(std::string_view);
template std::optional<FeedbackKind> outcome_from_string<FeedbackKind>(std::string_view);
template std::optional<PathPlanStatus> outcome_from_string<PathPlanStatus>(std::string_view);
template std::optional<UnitStatus> outcome_from_string<UnitStatus>(std::string_view);

}  // namespace lwm
