// upsample/cubic: a smooth path through every waypoint. Each leg between two waypoints is a cubic
// Hermite curve whose tangents are Catmull-Rom's, taken over the legs' end-effector lengths, so
// the curve bends through a waypoint instead of turning a corner there. Like upsample/linear
// (plugins/upsample/linear/linear_upsampler.cpp) the first sub-state is the first waypoint, every
// waypoint is itself a sub-state, in order, and consecutive sub-states are at most max_step apart
// in end-effector position. It says which waypoint each sub-state heads for, as the upsampler's
// contract asks (Upsampled, engine/include/lwm/stage.hpp): the sub-states of the leg into
// waypoint k, it included, head for k. The engine's feedback and replanning read those indices.
//
// Object, goal and gripper follow with the same weights as the end effector, so an object the
// program carries at a fixed offset from the end effector keeps that offset; the gripper stays
// between its two waypoints' values. A waypoint repeated in place (a stop, e.g. to close the
// gripper) has no length, so the curve arrives at it and leaves it along the straight legs.
#include <lwm/error.hpp>
#include <lwm/param_table.hpp>
#include <lwm/stage.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

/// Sub-states one plan may have at most, as upsample/linear bounds them.
constexpr double kMaxSubstates = 100000;
/// Legs shorter than this (m) are a stop: one sub-state, the waypoint itself.
constexpr double kStill = 1e-9;

/// The plugin's parameters, one table: the manifest, parsing and the range checks, which the
/// host applies before the factory runs (lwm/param_table.hpp).
struct Options {
  double max_step, tension;
};

const lwm::ParamTable<Options>& options_table() {
  static const lwm::ParamTable<Options> t =
      lwm::ParamTable<Options>()
          .add("max_step", &Options::max_step, "0.01", "(0, inf)", "largest end-effector distance between sub-states (m)")
          .add("tension", &Options::tension, "0", "[0, 1]", "0: Catmull-Rom tangents; 1: straight legs between waypoints");
  return t;
}

class CubicUpsampler final : public lwm::Upsampler {
 public:
  CubicUpsampler(const lwm::Params& p, const lwm::HostContext&) {
    const Options o = options_table().parse(p);
    max_step_ = o.max_step;
    tension_ = o.tension;
  }

  lwm::Upsampled upsample(const lwm::Trajectory& w) const override {
    lwm::Upsampled out;
    if (w.empty()) return out;
    const std::size_t n = w.size();
    std::vector<double> length(n, 0.0);  // length[k]: end-effector length of the leg into k
    for (std::size_t k = 1; k < n; ++k) length[k] = (w[k].ee - w[k - 1].ee).norm();
    std::vector<lwm::Waypoint> slope(n);  // d(waypoint)/d(metre of end-effector path) at each one
    for (std::size_t k = 0; k < n; ++k) slope[k] = tangent(w, length, k);
    auto add = [&out](const lwm::Waypoint& s, std::size_t heads_for) {
      out.substates.push_back(s);
      out.waypoint_of.push_back(static_cast<int>(heads_for));
    };
    add(w.front(), 0);
    for (std::size_t k = 1; k < n; ++k) {
      if (length[k] <= kStill) {
        add(w[k], k);
        continue;
      }
      const long steps = leg_steps(w[k - 1], w[k], slope[k - 1], slope[k], length[k]);
      if (!(static_cast<double>(out.substates.size() + steps) <= kMaxSubstates))
        throw lwm::Error("upsample/cubic: max_step=" + std::to_string(max_step_) + " would make more than " +
                         std::to_string(static_cast<long>(kMaxSubstates)) + " sub-states from " +
                         std::to_string(n) + " waypoints: raise max_step");
      for (long j = 1; j < steps; ++j)
        add(point(w[k - 1], w[k], slope[k - 1], slope[k], length[k], double(j) / double(steps)), k);
      add(w[k], k);  // the waypoint itself, exactly
    }
    return out;
  }

 private:
  /// Catmull-Rom's tangent at waypoint k over the neighbouring legs' lengths, one-sided at the
  /// ends, scaled by (1 - tension).
  lwm::Waypoint tangent(const lwm::Trajectory& w, const std::vector<double>& length, std::size_t k) const {
    const std::size_t prev = k == 0 ? 0 : k - 1, next = std::min(k + 1, w.size() - 1);
    const double span = (k == 0 ? 0.0 : length[k]) + (next == k ? 0.0 : length[next]);
    lwm::Waypoint m;  // all zero
    if (span <= kStill) return m;
    const double s = (1.0 - tension_) / span;
    m.ee = s * (w[next].ee - w[prev].ee);
    m.obj = s * (w[next].obj - w[prev].obj);
    m.goal = s * (w[next].goal - w[prev].goal);
    m.gripper = s * (w[next].gripper - w[prev].gripper);
    return m;
  }

  /// The cubic Hermite point at u in [0, 1] of the leg a -> b of end-effector length `len`.
  static lwm::Waypoint point(const lwm::Waypoint& a, const lwm::Waypoint& b, const lwm::Waypoint& ma,
                             const lwm::Waypoint& mb, double len, double u) {
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = (u3 - 2 * u2 + u) * len;
    const double h01 = -2 * u3 + 3 * u2, h11 = (u3 - u2) * len;
    lwm::Waypoint p;
    p.ee = h00 * a.ee + h10 * ma.ee + h01 * b.ee + h11 * mb.ee;
    p.obj = h00 * a.obj + h10 * ma.obj + h01 * b.obj + h11 * mb.obj;
    p.goal = h00 * a.goal + h10 * ma.goal + h01 * b.goal + h11 * mb.goal;
    const double g = h00 * a.gripper + h10 * ma.gripper + h01 * b.gripper + h11 * mb.gripper;
    p.gripper = std::clamp(g, std::min(a.gripper, b.gripper), std::max(a.gripper, b.gripper));
    return p;
  }

  /// Equal parameter steps on one leg, as few as keep every end-effector step within max_step
  /// (the curve's speed varies along the leg, so the count is raised until the widest step fits).
  long leg_steps(const lwm::Waypoint& a, const lwm::Waypoint& b, const lwm::Waypoint& ma,
                 const lwm::Waypoint& mb, double len) const {
    double steps = std::max(1.0, std::ceil(len / max_step_ - 1e-9));
    while (steps <= kMaxSubstates) {
      const long count = static_cast<long>(steps);
      double widest = 0.0;
      lwm::Vec3 last = a.ee;
      for (long j = 1; j <= count; ++j) {
        const lwm::Vec3 next = point(a, b, ma, mb, len, double(j) / double(count)).ee;
        widest = std::max(widest, (next - last).norm());
        last = next;
      }
      if (widest <= max_step_) return count;
      steps = std::max(steps + 1, std::ceil(steps * widest / max_step_));
    }
    return static_cast<long>(steps);  // over the bound: upsample() reports it
  }

  double max_step_, tension_;
};

}  // namespace

LWM_PLUGIN_TABLE(CubicUpsampler, "upsample", "cubic", "1.0.0",
                 "Smooth cubic (Catmull-Rom) path through every waypoint with a maximum end-effector step",
                 options_table());
