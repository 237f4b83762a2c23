#pragma once
// What replan/ompl and replan/llm (as its fallback) share: the OMPL detour around obstacles in
// the FCL mirror (lwm::detour_waypoints), its parameters, and the gripper scene kept per task.
// Header-only, included by both plugins' sources.
#include <lwm/error.hpp>
#include <lwm/planning.hpp>
#include <lwm/stage.hpp>
#include <lwm/text.hpp>

#include <memory>
#include <string>
#include <vector>

// The ParamSpec entries of the detour, for LWM_PLUGIN(...).
#define LWM_OMPL_DETOUR_PARAMS                                                                         \
  {"planner", "string", "RRTConnect",                                                                  \
   "OMPL planner: RRTConnect, RRT, RRTstar, InformedRRTstar, LazyRRT, BiTRRT, TRRT, PRM, PRMstar, "    \
   "LazyPRM, LazyPRMstar, KPIECE1, BKPIECE1, LBKPIECE1, EST, BiEST, SBL, STRIDE, BITstar, ABITstar, "  \
   "FMT, BFMT"},                                                                                       \
      {"time_limit", "double", "1", "s per planned detour, planning and simplification together"},   \
      {"simplify", "bool", "true", "shortcut the planned path within what is left of time_limit"},    \
      {"max_iterations", "int", "0",                                                                   \
       "planner iterations at most besides the time limit (0: none); makes anytime planners "          \
       "deterministic"},                                                                                \
      {"range", "double", "0", "m, the planner's step (range) when it has one; 0: OMPL's default"},    \
      {"resolution", "double", "0.0025", "m between states checked along planned motions"},            \
      {"clearance", "double", "0.01", "m the gripper is grown by while planning, away from the ends"}, \
      {"allow_approximate", "bool", "false", "accept OMPL's approximate solutions (else a failure)"},  \
      {"seed", "int", "1", "seed of OMPL's random generators, set before every plan (process-global)"}, \
      {"check_step", "double", "0.005", "m between gripper poses checked on straight segments"},        \
      {"escape_distance", "double", "0.05", "m searched for a free point when starting in collision"},  \
      {"max_detours", "int", "8", "planned detours per replan at most"},                               \
      {"tolerance", "double", "0.002", "m: contacts shallower than this are touching, not collisions"}, \
      {"padding", "double", "0", "m added to the gripper's shapes in collision checks"},                \
      {"gripper_bodies", "string", "", "comma-separated links moved with the tcp besides the task's"},  \
      {"allowed_contacts", "string", "", "comma-separated bodies the gripper may touch besides the task's"}

namespace lwm::replan {

class OmplDetour {
 public:
  /// Reads LWM_OMPL_DETOUR_PARAMS; throws lwm::Error (naming `who`) for bad values, e.g. an
  /// unknown planner.
  OmplDetour(const Params& p, const std::string& who) {
    PathPlannerOptions& o = options_.planner;
    o.planner = p.str("planner");
    try {
      check_path_planner(o.planner);
    } catch (const Error& e) {
      throw Error(who + ": planner: " + e.what());
    }
    o.time_limit = p.num("time_limit");
    o.simplify = p.flag("simplify");
    o.max_iterations = p.integer("max_iterations");
    o.range = p.num("range");
    o.resolution = p.num("resolution");
    o.clearance = p.num("clearance");
    o.allow_approximate = p.flag("allow_approximate");
    const long seed = p.integer("seed");
    options_.check_step = p.num("check_step");
    options_.escape_distance = p.num("escape_distance");
    options_.max_detours = static_cast<int>(p.integer("max_detours"));
    scene_.tolerance = p.num("tolerance");
    scene_.padding = p.num("padding");
    scene_.extra_gripper_bodies = split_names(p.str("gripper_bodies"));
    scene_.extra_allowed = split_names(p.str("allowed_contacts"));
    auto need = [&](bool ok, const std::string& what) {
      if (!ok) throw Error(who + ": " + what);
    };
    need(o.time_limit > 0, "time_limit must be > 0");
    need(o.max_iterations >= 0, "max_iterations must be >= 0");
    need(o.range >= 0, "range must be >= 0");
    need(o.resolution > 0, "resolution must be > 0");
    need(o.clearance >= 0, "clearance must be >= 0");
    need(seed >= 1 && seed <= 0xFFFFFFFFL, "seed must be in [1, 4294967295]");
    need(options_.check_step > 0, "check_step must be > 0");
    need(options_.escape_distance >= 0, "escape_distance must be >= 0");
    need(options_.max_detours >= 1, "max_detours must be >= 1");
    need(scene_.tolerance >= 0, "tolerance must be >= 0");
    o.seed = static_cast<std::uint32_t>(seed);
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
