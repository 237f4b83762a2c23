// Newton-Raphson on the controller variables: find the action a whose one-step prediction puts
// the tool centre point on the next sub-state, a ← a − Jᵀ(JJᵀ + λI)⁻¹(f(a) − target), damped so
// that singular or redundant Jacobians (joint velocities, zero gripper columns) stay well-posed.
// The position part is then scaled (not clipped per channel) into [-1, 1], which keeps its
// direction, and the gripper channels are written from the sub-state's closure.
#include <lwm/param_table.hpp>
#include <lwm/stage.hpp>

#include <Eigen/Dense>

namespace {

struct Options {
  double damping;
  long iterations;
  double tolerance;
};

const lwm::ParamTable<Options>& options_table() {
  using O = Options;
  static const lwm::ParamTable<Options> t =
      lwm::ParamTable<Options>()
          .add("damping", &O::damping, "1e-6", "[0, inf)", "Levenberg damping added to J*J^T")
          .add("iterations", &O::iterations, "4", "[1, 1000]", "Newton iterations per action")
          .add("tolerance", &O::tolerance, "1e-6", "[0, inf)",
               "stop when the predicted tool centre point is this close (m)");
  return t;
}

class NewtonActionPlanner final : public lwm::ActionPlanner {
 public:
  NewtonActionPlanner(const lwm::Params& p, const lwm::HostContext&) : o_(options_table().parse(p)) {}

  lwm::Action plan(const lwm::ActionModel& model, const lwm::State&,
                   const lwm::Waypoint& target) const override {
    lwm::Action a = lwm::Action::Zero(model.dim());
    for (long k = 0; k < o_.iterations; ++k) {
      const lwm::Vec3 r = model.predict_tcp(a) - target.ee;
      if (r.norm() <= o_.tolerance) break;
      const Eigen::MatrixXd J = model.jacobian(a);
      const Eigen::Matrix3d JJt = J * J.transpose() + o_.damping * Eigen::Matrix3d::Identity();
      a -= J.transpose() * JJt.ldlt().solve(r);
    }
    const double peak = a.cwiseAbs().maxCoeff();
    if (peak > 1.0) a /= peak;
    model.set_gripper(a, target.gripper);
    return a;
  }

 private:
  Options o_;
};

}  // namespace

LWM_PLUGIN_TABLE(NewtonActionPlanner, "action", "newton", "1.0.0",
                 "Damped Newton-Raphson on the controller variables through the action model's Jacobian",
                 options_table());
