// Key functions of the plugin interfaces: defined once, here in the engine library, so every
// plugin shares one typeinfo per interface and dynamic_cast works across libraries.
#include <lwm/plugin.hpp>
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <lwm/error.hpp>

#include <charconv>
#include <cmath>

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

std::string base_task_name(const std::string& name) {
  static const std::string kDynamic = "-dynamic";
  const bool dynamic = name.size() > kDynamic.size() &&
                       name.compare(name.size() - kDynamic.size(), kDynamic.size(), kDynamic) == 0;
  return dynamic ? name.substr(0, name.size() - kDynamic.size()) : name;
}

}  // namespace lwm
