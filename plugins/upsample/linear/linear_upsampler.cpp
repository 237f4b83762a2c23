// Linear interpolation between waypoints, so that consecutive sub-states are at most max_step
// apart in end-effector position. Object, goal and gripper are interpolated alongside.
#include <lwm/error.hpp>
#include <lwm/stage.hpp>

#include <cmath>

namespace {

class LinearUpsampler final : public lwm::Upsampler {
 public:
  LinearUpsampler(const lwm::Params& p, const lwm::HostContext&) : max_step_(p.num("max_step")) {
    if (!(max_step_ > 0)) throw lwm::Error("upsample/linear: max_step must be > 0");
  }

  lwm::Trajectory upsample(const lwm::Trajectory& w) const override {
    lwm::Trajectory out;
    if (w.empty()) return out;
    out.push_back(w.front());
    for (std::size_t k = 1; k < w.size(); ++k) {
      const lwm::Waypoint& a = w[k - 1];
      const lwm::Waypoint& b = w[k];
      const int n = std::max(1, static_cast<int>(std::ceil((b.ee - a.ee).norm() / max_step_ - 1e-9)));
      for (int j = 1; j <= n; ++j) {
        const double t = static_cast<double>(j) / n;
        lwm::Waypoint s;
        s.ee = a.ee + t * (b.ee - a.ee);
        s.obj = a.obj + t * (b.obj - a.obj);
        s.goal = a.goal + t * (b.goal - a.goal);
        s.gripper = a.gripper + t * (b.gripper - a.gripper);
        out.push_back(s);
      }
    }
    return out;
  }

 private:
  double max_step_;
};

}  // namespace

LWM_PLUGIN(LinearUpsampler, "upsample", "linear", "1.0.0",
           "Linear interpolation between waypoints with a maximum end-effector step",
           {"max_step", "double", "0.01", "largest end-effector distance between sub-states (m)"});
