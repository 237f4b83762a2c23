// OMPL behind plan_path (planning.hpp): R^3 for the tool centre point, validity from the FCL
// mirror through GripperScene, planners by name, one time budget for planning and simplification.
#include "ompl_status.hpp"

#include <lwm/error.hpp>
#include <lwm/planning.hpp>
#include <lwm/text.hpp>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace lwm {

namespace {

using PlannerFactory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
PlannerFactory factory() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

const std::vector<std::pair<std::string, PlannerFactory>>& planners() {
  static const std::vector<std::pair<std::string, PlannerFactory>> all = {
      {"RRTConnect", factory<og::RRTConnect>()},   {"RRT", factory<og::RRT>()},
      {"RRTstar", factory<og::RRTstar>()},         {"InformedRRTstar", factory<og::InformedRRTstar>()},
      {"LazyRRT", factory<og::LazyRRT>()},         {"BiTRRT", factory<og::BiTRRT>()},
      {"TRRT", factory<og::TRRT>()},               {"PRM", factory<og::PRM>()},
      {"PRMstar", factory<og::PRMstar>()},         {"LazyPRM", factory<og::LazyPRM>()},
      {"LazyPRMstar", factory<og::LazyPRMstar>()}, {"KPIECE1", factory<og::KPIECE1>()},
      {"BKPIECE1", factory<og::BKPIECE1>()},       {"LBKPIECE1", factory<og::LBKPIECE1>()},
      {"EST", factory<og::EST>()},                 {"BiEST", factory<og::BiEST>()},
      {"SBL", factory<og::SBL>()},                 {"STRIDE", factory<og::STRIDE>()},
      {"BITstar", factory<og::BITstar>()},         {"ABITstar", factory<og::ABITstar>()},
      {"FMT", factory<og::FMT>()},                 {"BFMT", factory<og::BFMT>()},
  };
  return all;
}

const PlannerFactory& planner_factory(const std::string& name) {
  for (const auto& [n, f] : planners())
    if (n == name) return f;
  check_path_planner(name);  // throws with the list
  throw Error("unknown OMPL planner '" + name + "'");
}

/// Reseeding OMPL's global seed generator and building the planner must not interleave with
/// another plan; this also keeps the global log level consistent.
std::mutex& plan_mutex() {
  static std::mutex m;
  return m;
}

class LogLevelGuard {
 public:
  explicit LogLevelGuard(bool verbose) : saved_(ompl::msg::getLogLevel()) {
    if (!verbose) ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  }
  ~LogLevelGuard() { ompl::msg::setLogLevel(saved_); }

 private:
  ompl::msg::LogLevel saved_;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Vec3 to_vec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1], r->values[2]};
}

std::string bodies_at(const GripperScene& scene, const Vec3& p) {
  std::vector<std::string> names;
  for (const CollisionContact& c : scene.contacts(p, 8)) names.push_back(c.body_b);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "nothing (only the clearance margin)" : out;
}

}  // namespace

const std::vector<std::string>& path_planner_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, f] : planners()) n.push_back(name);
    return n;
  }();
  return names;
}

void check_path_planner(const std::string& name) {
  const auto& names = path_planner_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string msg = "unknown OMPL planner '" + name + "'";
  const std::string c = closest_name(name, names);
  if (!c.empty()) msg += "; did you mean '" + c + "'?";
  msg += " (known:";
  for (const auto& n : names) msg += " " + n;
  throw Error(msg + ")");
}

PathPlanResult plan_path(const GripperScene& scene, const Vec3& start, const Vec3& goal, const Box& bounds,
                         const PathPlannerOptions& o) {
  const PlannerFactory& make_planner = planner_factory(o.planner);
  if (!start.allFinite() || !goal.allFinite())
    throw Error("plan_path: start " + fmt_fixed(start, 3) + " or goal " + fmt_fixed(goal, 3) + " is not finite");
  if (!(o.time_limit > 0)) throw Error("plan_path: time_limit must be > 0");
  if (!(o.resolution > 0)) throw Error("plan_path: resolution must be > 0");
  PathPlanResult result;
  const auto t0 = std::chrono::steady_clock::now();

  std::lock_guard<std::mutex> lock(plan_mutex());
  // Every RNG OMPL creates from here on (planner, samplers, simplifier) draws its seed from the
  // generator reseeded here, so the plan depends only on its inputs. OMPL logs an error when
  // reseeding after its first RNG but reseeds all the same; that message is silenced.
  {
    ompl::msg::LogLevel saved = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(o.seed == 0 ? 1u : o.seed);
    ompl::msg::setLogLevel(saved);
  }
  LogLevelGuard quiet(o.verbose);

  // The workspace, grown to hold both ends: a tcp that lags slightly outside it must still plan.
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  for (int k = 0; k < 3; ++k) {
    b.setLow(k, std::min({bounds.lo[k], start[k], goal[k]}) - 1e-6);
    b.setHigh(k, std::max({bounds.hi[k], start[k], goal[k]}) + 1e-6);
  }
  space->setBounds(b);
  space->setLongestValidSegmentFraction(std::min(1.0, o.resolution / space->getMaximumExtent()));

  auto si = std::make_shared<ob::SpaceInformation>(space);
  const std::vector<Shape> plain = scene.gripper();
  const std::vector<Shape> padded = o.clearance > 0 ? inflate(plain, o.clearance) : std::vector<Shape>{};
  const double taper = o.clearance_taper;
  si->setStateValidityChecker([&, start, goal](const ob::State* s) {
    const Vec3 p = to_vec(s);
    if (scene.collides(plain, p)) return false;
    if (padded.empty() || std::min((p - start).norm(), (p - goal).norm()) < taper) return true;
    return !scene.collides(padded, p);
  });
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> from(space), to(space);
  for (int k = 0; k < 3; ++k) {
    from[k] = start[k];
    to[k] = goal[k];
  }
  pdef->setStartAndGoalStates(from, to);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  ob::PlannerPtr planner = make_planner(si);
  if (o.range > 0 && planner->params().hasParam("range"))
    planner->params().setParam("range", std::to_string(o.range));
  planner->setProblemDefinition(pdef);
  planner->setup();

  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(o.time_limit);
  if (o.max_iterations > 0) {
    auto count = std::make_shared<std::atomic<long>>(0);
    const long cap = o.max_iterations;
    ptc = ob::plannerOrTerminationCondition(
        ptc, ob::PlannerTerminationCondition([count, cap] { return ++*count > cap; }));
  }
  ob::PlannerStatus status;
  try {
    status = planner->solve(ptc);
  } catch (const std::exception& e) {
    status = ob::PlannerStatus(ob::PlannerStatus::CRASH);
    result.error = std::string("OMPL threw: ") + e.what();
  }
  result.plan_s = seconds_since(t0);
  result.status = path_plan_status(status);

  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
  const bool approximate = status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
  if (!exact && !(approximate && o.allow_approximate)) {
    if (result.error.empty()) {
      if (status == ob::PlannerStatus::INVALID_START)
        result.error = "the gripper collides at the start " + fmt_fixed(start, 3) + " with " + bodies_at(scene, start);
      else if (status == ob::PlannerStatus::INVALID_GOAL)
        result.error = "the gripper collides at the goal " + fmt_fixed(goal, 3) + " with " + bodies_at(scene, goal);
      else if (approximate)
        result.error = o.planner + " found only an approximate path, ending " +
                       std::to_string(pdef->getSolutionDifference()) + " m from the goal " + fmt_fixed(goal, 3);
      else
        result.error = o.planner + " found no path from " + fmt_fixed(start, 3) + " to " + fmt_fixed(goal, 3) +
                       " within " + std::to_string(o.time_limit) + " s";
    }
    if (approximate) result.goal_gap = pdef->getSolutionDifference();
    return result;
  }

  auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  og::PathGeometric simplified(*path);
  const double remaining = o.time_limit - result.plan_s;
  if (o.simplify && remaining > 0) {
    const auto t1 = std::chrono::steady_clock::now();
    og::PathSimplifier simplifier(si);
    // atLeastOnce = false: simplification stays within what planning left of the budget.
    const bool valid = simplifier.simplify(simplified, remaining, false);
    if (valid && simplified.check()) *path = simplified;
    result.simplify_s = seconds_since(t1);
  }
  for (std::size_t i = 0; i < path->getStateCount(); ++i) result.path.push_back(to_vec(path->getState(i)));
  for (std::size_t i = 1; i < result.path.size(); ++i) result.length += (result.path[i] - result.path[i - 1]).norm();
  result.goal_gap = result.path.empty() ? 0.0 : (result.path.back() - goal).norm();
  result.ok = !result.path.empty();
  if (!result.ok) result.error = o.planner + " reported a solution without states";
  return result;
}

}  // namespace lwm
