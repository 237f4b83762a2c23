#pragma once
// Reads what generate_trajectory returned (a Lua value on the stack) into a Trajectory, treating it
// as untrusted data: exact shape, finite numbers, workspace bounds and a count limit. Uses only
// raw Lua API calls that cannot raise errors, so it runs outside protected mode.
#include <lwm/state.hpp>

#include <cstddef>
#include <string>
#include <vector>

struct lua_State;

namespace lwm::lua {

struct TrajectoryRules {
  std::size_t max_waypoints = 1000;
  bool check_workspace = true;
  Box workspace;            ///< where ee waypoints must lie
  double tolerance = 0.0;   ///< metres allowed outside `workspace`
  std::size_t max_listed = 6;  ///< problems spelled out in full; the rest are counted
};

struct TrajectoryReading {
  Trajectory waypoints;
  std::vector<std::string> problems;  ///< at most max_listed, in waypoint order
  std::size_t problem_count = 0;
  bool ok() const { return problem_count == 0; }
  /// One text for the world model: every listed problem and the expected format.
  std::string feedback() const;
};

/// Waypoints are numbered from 1 in messages, as Lua code indexes them.
TrajectoryReading read_trajectory(lua_State* L, int index, const TrajectoryRules& rules);

}  // namespace lwm::lua
