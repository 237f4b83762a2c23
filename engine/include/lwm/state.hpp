#pragma once
// The program-level state space of the paper: what a code-space program reads and returns.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace lwm {

using Vec3 = Eigen::Vector3d;
using Action = Eigen::VectorXd;

/// One part of a task with several (a kitchen/multi element, docs/kitchen.md): its name, its
/// point and where that point is once the part is done.
struct StateElement {
  std::string name;
  Vec3 obj = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
};

/// Where the end effector (tool centre point), the task object and the goal are, and how closed
/// the gripper is. `gripper` is a closure in [0, 1]: 0 fully open, 1 fully closed.
struct State {
  Vec3 ee = Vec3::Zero();
  Vec3 obj = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
  double gripper = 0.0;
  /// Every part of a task with several, in the order the task lists them (obj and goal are then
  /// the first part not yet done); empty for single-object tasks. A program gets it as its fifth
  /// argument `elements` (docs/llm.md, "Tasks with several elements"); waypoints leave it empty.
  std::vector<StateElement> elements;
};

/// A waypoint is a desired State; a trajectory is the ordered list a program returns.
using Waypoint = State;
using Trajectory = std::vector<Waypoint>;

/// Axis-aligned box, e.g. the region the end effector may reach.
struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  bool contains(const Vec3& p, double tol = 0.0) const {
    return (p.array() >= lo.array() - tol).all() && (p.array() <= hi.array() + tol).all();
  }
  Vec3 clamp(const Vec3& p) const { return p.cwiseMax(lo).cwiseMin(hi); }
};

}  // namespace lwm
