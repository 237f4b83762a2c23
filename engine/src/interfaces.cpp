// Key functions of the plugin interfaces: defined once, here in the engine library, so every
// plugin shares one typeinfo per interface and dynamic_cast works across libraries. Also Params
// and the upsampler's contract.
#include <lwm/plugin.hpp>
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <lwm/error.hpp>

#include <charconv>
#include <cmath>
#include <string>

namespace lwm {

Plugin::~Plugin() = default;
TaskFamily::~TaskFamily() = default;
Task::~Task() = default;
ActionModel::~ActionModel() = default;
WorldModel::~WorldModel() = default;
TrajectoryFn::~TrajectoryFn() = default;
CodeSpace::~CodeSpace() = default;
Upsampler::~Upsampler() = default;
ActionPlanner::~ActionPlanner() = default;
Learner::~Learner() = default;
PlannerOracle::~PlannerOracle() = default;
FeedbackMonitor::~FeedbackMonitor() = default;
Replanner::~Replanner() = default;

std::string Params::str(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw Error("parameter '" + key + "' is not declared by this plugin");
  return it->second;
}

double Params::num(const std::string& key) const {
  const std::string v = str(key);
  try {
    std::size_t used = 0;
    double d = std::stod(v, &used);
    if (used == v.size() && std::isfinite(d)) return d;
  } catch (const std::exception&) {
  }
  throw Error("parameter '" + key + "': '" + v + "' is not a finite number");
}

long Params::integer(const std::string& key) const {
  const std::string v = str(key);
  long out = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || p != v.data() + v.size())
    throw Error("parameter '" + key + "': '" + v + "' is not an integer");
  return out;
}

bool Params::flag(const std::string& key) const {
  const std::string v = str(key);
  if (v == "true" || v == "1" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "0" || v == "no" || v == "off") return false;
  throw Error("parameter '" + key + "': '" + v + "' is not a boolean (true/false)");
}

namespace {
/// "1 sub-state", "2 sub-states".
std::string count_of(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}
}  // namespace

std::string upsample_contract_breach(const Upsampled& plan, std::size_t waypoints) {
  const std::vector<int>& of = plan.waypoint_of;
  const std::size_t n = plan.substates.size();
  if (of.size() != n)
    return "it returned " + count_of(n, "sub-state", "sub-states") + " but " +
           count_of(of.size(), "waypoint index", "waypoint indices");
  if (waypoints == 0)
    return n == 0 ? "" : "it returned " + count_of(n, "sub-state", "sub-states") + " for no waypoints";
  if (n == 0) return "it returned no sub-states for " + count_of(waypoints, "waypoint", "waypoints");
  const int last = static_cast<int>(waypoints) - 1;
  if (of.front() != 0) return "its first sub-state heads for waypoint " + std::to_string(of.front()) + ", not 0";
  for (std::size_t i = 0; i < n; ++i) {
    if (of[i] < 0 || of[i] > last)
      return "sub-state " + std::to_string(i) + " heads for waypoint " + std::to_string(of[i]) + " of " +
             std::to_string(waypoints);
    if (i > 0 && of[i] < of[i - 1])
      return "sub-state " + std::to_string(i) + " heads for waypoint " + std::to_string(of[i]) +
             " after sub-state " + std::to_string(i - 1) + " headed for waypoint " + std::to_string(of[i - 1]);
  }
  if (of.back() != last)
    return "its last sub-state heads for waypoint " + std::to_string(of.back()) + ", not the last one (" +
           std::to_string(last) + ")";
  return "";
}

std::string base_task_name(const std::string& name) {
  static const std::string kDynamic = "-dynamic";
  const bool dynamic = name.size() > kDynamic.size() &&
                       name.compare(name.size() - kDynamic.size(), kDynamic.size(), kDynamic) == 0;
  return dynamic ? name.substr(0, name.size() - kDynamic.size()) : name;
}

}  // namespace lwm
