#pragma once
// What replan/ompl and replan/llm (as its fallback) share: the OMPL detour around obstacles in
// the FCL mirror (lwm::detour_waypoints), its parameters, and the gripper scene kept per task.
// Header-only, included by both plugins' sources.
#include <lwm/error.hpp>
#include <lwm/param_table.hpp>
#include <lwm/planning.hpp>
#include <lwm/stage.hpp>
#include <lwm/text.hpp>

#include <memory>
#include <string>
#include <vector>

namespace lwm::replan {

/// The detour's parameters as declared.
struct DetourParams {
  std::string planner;
  double time_limit;
  bool simplify;
  long max_iterations;
  double range, resolution, clearance;
  bool allow_approximate;
  long seed;
  double check_step, escape_distance;
  int max_detours;
  double tolerance, padding;
  std::string gripper_bodies, allowed_contacts;
};

/// The detour's parameters: replan/ompl's whole table, and part of replan/llm's (its fallback).
inline const ParamTable<DetourParams>& detour_table() {
  using O = DetourParams;
  static const ParamTable<DetourParams> t =
      ParamTable<DetourParams>()
          .add("planner", &O::planner, "RRTConnect", "",
               "OMPL planner: RRTConnect, RRT, RRTstar, InformedRRTstar, LazyRRT, BiTRRT, TRRT, PRM, PRMstar, "
               "LazyPRM, LazyPRMstar, KPIECE1, BKPIECE1, LBKPIECE1, EST, BiEST, SBL, STRIDE, BITstar, ABITstar, "
               "FMT, BFMT")
          .add("time_limit", &O::time_limit, "1", "(0, 3600]", "s per planned detour, planning and simplification together")
          .add("simplify", &O::simplify, "true", "", "shortcut the planned path within what is left of time_limit")
          .add("max_iterations", &O::max_iterations, "0", "[0, inf)",
               "planner iterations at most besides the time limit (0: none); makes anytime planners deterministic")
          .add("range", &O::range, "0", "[0, inf)", "m, the planner's step (range) when it has one; 0: OMPL's default")
          .add("resolution", &O::resolution, "0.0025", "(0, inf)", "m between states checked along planned motions")
          .add("clearance", &O::clearance, "0.01", "[0, inf)", "m the gripper is grown by while planning, away from the ends")
          .add("allow_approximate", &O::allow_approximate, "false", "",
               "accept OMPL's approximate solutions (else a failure)")
          .add("seed", &O::seed, "1", "[1, 4294967295]",
               "seed of OMPL's random generators, set before every plan (process-global)")
          .add("check_step", &O::check_step, "0.005", "(0, inf)", "m between gripper poses checked on straight segments")
          .add("escape_distance", &O::escape_distance, "0.05", "[0, inf)",
               "m searched for a free point when starting in collision")
          .add("max_detours", &O::max_detours, "8", "[1, 1000]", "planned detours per replan at most")
          .add("tolerance", &O::tolerance, "0.002", "[0, inf)", "m: contacts shallower than this are touching, not collisions")
          .add("padding", &O::padding, "0", "", "m added to the gripper's shapes in collision checks")
          .add("gripper_bodies", &O::gripper_bodies, "", "", "comma-separated links moved with the tcp besides the task's")
          .add("allowed_contacts", &O::allowed_contacts, "", "",
               "comma-separated bodies the gripper may touch besides the task's");
  return t;
}

class OmplDetour {
 public:
  /// Throws lwm::ParamError for a planner OMPL does not have.
  explicit OmplDetour(const DetourParams& d) {
    PathPlannerOptions& o = options_.planner;
    o.planner = d.planner;
    try {
      check_path_planner(o.planner);
    } catch (const Error& e) {
      throw ParamError("planner", e.what());
    }
    o.time_limit = d.time_limit;
    o.simplify = d.simplify;
    o.max_iterations = d.max_iterations;
    o.range = d.range;
    o.resolution = d.resolution;
    o.clearance = d.clearance;
    o.allow_approximate = d.allow_approximate;
    o.seed = static_cast<std::uint32_t>(d.seed);
    options_.check_step = d.check_step;
    options_.escape_distance = d.escape_distance;
    options_.max_detours = d.max_detours;
    scene_.tolerance = d.tolerance;
    scene_.padding = d.padding;
    scene_.extra_gripper_bodies = split_names(d.gripper_bodies);
    scene_.extra_allowed = split_names(d.allowed_contacts);
  }

  /// A detour for the rest of the plan, or ok == false with the reason in `note`.
  ReplanResult replan(const ReplanRequest& r) {
    ReplanResult out;
    if (r.feedback.kind == FeedbackKind::lost_object) {
      out.note = "OMPL: a detour cannot recover a lost object";
      return out;
    }
    if (r.waypoints.empty()) {
      out.note = "OMPL: no waypoints to repair (the program itself failed)";
      return out;
    }
    if (r.task.physics() == nullptr) {
      out.note = "OMPL: task " + r.task.spec().full_name() + " has no physics world to plan in";
      return out;
    }
    if (!scene_of_ || task_ != &r.task) {
      scene_of_ = std::make_unique<GripperScene>(r.task, scene_);
      task_ = &r.task;
    } else {
      scene_of_->update(r.task);
    }
    DetourResult d = detour_waypoints(*scene_of_, r.now, r.waypoints, r.at_waypoint, r.task.spec().workspace, options_);
    last_ = d;
    if (!d.ok) {
      out.note = "OMPL: " + d.note;
      return out;
    }
    if (d.detours + d.dropped == 0 && !d.escaped) {
      out.note = "OMPL: the mirror shows nothing in the way of the rest of the plan, so there is no detour to make";
      return out;
    }
    out.ok = true;
    out.waypoints = std::move(d.waypoints);
    out.note = "OMPL: " + d.note;
    return out;
  }

  const DetourResult& last() const { return last_; }
  const DetourOptions& options() const { return options_; }
  const GripperSceneOptions& scene_options() const { return scene_; }

 private:
  DetourOptions options_;
  GripperSceneOptions scene_;
  std::unique_ptr<GripperScene> scene_of_;
  const Task* task_ = nullptr;
  DetourResult last_;
};

}  // namespace lwm::replan
