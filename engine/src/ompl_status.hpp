#pragma once
// OMPL's planner status as lwm's PathPlanStatus (lwm/outcomes.hpp), whose to_string is the text
// OMPL's PlannerStatus::asString() gives; tests/engine/path_planner_test.cpp checks every value.
#include <lwm/outcomes.hpp>

#include <ompl/base/PlannerStatus.h>

namespace lwm {

inline PathPlanStatus path_plan_status(ompl::base::PlannerStatus::StatusType s) {
  using S = ompl::base::PlannerStatus;
  switch (s) {
    case S::INVALID_START: return PathPlanStatus::invalid_start;
    case S::INVALID_GOAL: return PathPlanStatus::invalid_goal;
    case S::UNRECOGNIZED_GOAL_TYPE: return PathPlanStatus::unrecognized_goal_type;
    case S::TIMEOUT: return PathPlanStatus::timeout;
    case S::APPROXIMATE_SOLUTION: return PathPlanStatus::approximate_solution;
    case S::EXACT_SOLUTION: return PathPlanStatus::exact_solution;
    case S::CRASH: return PathPlanStatus::crash;
    default: return PathPlanStatus::unknown;  // UNKNOWN, and ABORT, which asString() calls "Unknown status" too
  }
}

}  // namespace lwm
