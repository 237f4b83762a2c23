// Linear interpolation between waypoints, so that consecutive sub-states are at most max_step
// apart in end-effector position. Object, goal and gripper are interpolated alongside. Every
// waypoint is itself a sub-state; the sub-states of the leg into waypoint k, it included, head
// for k (Upsampled, engine/include/lwm/stage.hpp).
#include <lwm/error.hpp>
#include <lwm/param_table.hpp>
#include <lwm/stage.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {

/// Sub-states one plan may have at most. A task's horizon is at most a few hundred steps and
/// every sub-state takes at least one, so more are never executed; the bound keeps a tiny
/// max_step or far-apart waypoints from allocating without limit.
constexpr double kMaxSubstates = 100000;

struct Options {
  double max_step;
};

const lwm::ParamTable<Options>& options_table() {
  static const lwm::ParamTable<Options> t = lwm::ParamTable<Options>().add(
      "max_step", &Options::max_step, "0.01", "(0, inf)", "largest end-effector distance between sub-states (m)");
  return t;
}

class LinearUpsampler final : public lwm::Upsampler {
 public:
  LinearUpsampler(const lwm::Params& p, const lwm::HostContext&) : max_step_(options_table().parse(p).max_step) {}

  lwm::Upsampled upsample(const lwm::Trajectory& w) const override {
    lwm::Upsampled out;
    if (w.empty()) return out;
    // Counted in double first: a tiny max_step would overflow an int.
    std::vector<long> steps(w.size(), 0);
    double total = 1;
    for (std::size_t k = 1; k < w.size(); ++k) {
      const double n = std::max(1.0, std::ceil((w[k].ee - w[k - 1].ee).norm() / max_step_ - 1e-9));
      total += n;
      if (!(total <= kMaxSubstates)) {  // also catches a NaN distance
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "upsample/linear: max_step=%g would make %.4g sub-states from %zu waypoints (at most %.0f): "
                      "raise max_step",
                      max_step_, total_count(w), w.size(), kMaxSubstates);
        throw lwm::Error(buf);
      }
      steps[k] = static_cast<long>(n);
    }
    out.substates.reserve(static_cast<std::size_t>(total));
    out.waypoint_of.reserve(static_cast<std::size_t>(total));
    out.substates.push_back(w.front());
    out.waypoint_of.push_back(0);
    for (std::size_t k = 1; k < w.size(); ++k) {
      const lwm::Waypoint& a = w[k - 1];
      const lwm::Waypoint& b = w[k];
      const long n = steps[k];
      for (long j = 1; j <= n; ++j) {
        const double t = static_cast<double>(j) / static_cast<double>(n);
        lwm::Waypoint s;
        s.ee = a.ee + t * (b.ee - a.ee);
        s.obj = a.obj + t * (b.obj - a.obj);
        s.goal = a.goal + t * (b.goal - a.goal);
        s.gripper = a.gripper + t * (b.gripper - a.gripper);
        out.substates.push_back(s);
        out.waypoint_of.push_back(static_cast<int>(k));
      }
    }
    return out;
  }

 private:
  /// The sub-states the whole plan would have (for the error message).
  double total_count(const lwm::Trajectory& w) const {
    double total = 1;
    for (std::size_t k = 1; k < w.size(); ++k)
      total += std::max(1.0, std::ceil((w[k].ee - w[k - 1].ee).norm() / max_step_ - 1e-9));
    return total;
  }

  double max_step_;
};

}  // namespace

LWM_PLUGIN_TABLE(LinearUpsampler, "upsample", "linear", "1.0.0",
                 "Linear interpolation between waypoints with a maximum end-effector step", options_table());
