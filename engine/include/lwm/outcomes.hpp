#pragma once
// The outcomes the engine and its stages report, as enums. Each has to_string (the text written
// into result.json, status.json and the console, unchanged from when these were strings) and
// operator<< (for messages and test output); outcome_from_string reads a written one back.
#include <iosfwd>
#include <optional>
#include <string_view>

namespace lwm {

/// How an episode ended (EpisodeRecord::status).
enum class EpisodeStatus {
  success,        ///< the success rule held
  failure,        ///< horizon reached, or the task ended without success
  program_error,  ///< the program failed on this initial state
  physics_fault,  ///< the simulation became unstable
  stage_error,    ///< a stage threw
};

/// What the feedback stage saw go wrong, or about to go wrong (Feedback::kind).
enum class FeedbackKind {
  collision,    ///< the planned path runs the gripper into the scene
  stall,        ///< the tool centre point stopped following the plan
  jam,          ///< a large contact force on the robot
  lost_object,  ///< a held object left the gripper
  program,      ///< the program failed on this state
};

/// The outcome of one OMPL plan (PathPlanResult::status): ompl::base::PlannerStatus, whose
/// asString() texts to_string returns, plus not_run for a request refused before OMPL ran.
enum class PathPlanStatus {
  not_run,                 ///< "Not run"
  unknown,                 ///< "Unknown status" (OMPL 1.5 prints ABORT so too)
  invalid_start,           ///< "Invalid start"
  invalid_goal,            ///< "Invalid goal"
  unrecognized_goal_type,  ///< "Unrecognized goal type"
  timeout,                 ///< "Timeout"
  approximate_solution,    ///< "Approximate solution"
  exact_solution,          ///< "Exact solution"
  crash,                   ///< "Crash"
};

/// What happened to one unit of a batch (UnitOutcome::status, status.json's "status").
enum class UnitStatus {
  done,       ///< ran and wrote a complete result file
  skipped,    ///< complete before the batch started
  failed,     ///< non-zero exit, or no complete result file
  crashed,    ///< killed by a signal
  timed_out,  ///< killed after the unit time limit
};

/// Views of static text, null-terminated (so .data() can go to printf).
std::string_view to_string(EpisodeStatus s);
std::string_view to_string(FeedbackKind k);
std::string_view to_string(PathPlanStatus s);
std::string_view to_string(UnitStatus s);

std::ostream& operator<<(std::ostream& out, EpisodeStatus s);
std::ostream& operator<<(std::ostream& out, FeedbackKind k);
std::ostream& operator<<(std::ostream& out, PathPlanStatus s);
std::ostream& operator<<(std::ostream& out, UnitStatus s);

/// The outcome whose to_string is `text`, or nothing. Defined for the four enums above.
template <class Outcome>
std::optional<Outcome> outcome_from_string(std::string_view text);

}  // namespace lwm
