// Newton-Raphson on the controller variables: find the action a whose one-step prediction puts
// the tool centre point on the next sub-state, a ← a − Jᵀ(JJᵀ + λI)⁻¹(f(a) − target), damped so
// that singular or redundant Jacobians (joint velocities, zero gripper columns) stay well-posed.
// The position part is then scaled (not clipped per channel) into [-1, 1], which keeps its
// direction, and the gripper channels are written from the sub-state's closure.
#include <lwm/error.hpp>
#include <lwm/stage.hpp>

#include <Eigen/Dense>

namespace {

class NewtonActionPlanner final : public lwm::ActionPlanner {
 public:
  NewtonActionPlanner(const lwm::Params& p, const lwm::HostContext&)
      : damping_(p.num("damping")), iterations_(p.integer("iterations")), tolerance_(p.num("tolerance")) {
    if (damping_ < 0) throw lwm::ParamError("damping", "must be >= 0, got " + p.str("damping"));
    if (iterations_ < 1) throw lwm::ParamError("iterations", "must be >= 1, got " + p.str("iterations"));
  }

  lwm::Action plan(const lwm::ActionModel& model, const lwm::State&,
                   const lwm::Waypoint& target) const override {
    lwm::Action a = lwm::Action::Zero(model.dim());
    for (long k = 0; k < iterations_; ++k) {
      const lwm::Vec3 r = model.predict_tcp(a) - target.ee;
      if (r.norm() <= tolerance_) break;
      const Eigen::MatrixXd J = model.jacobian(a);
      const Eigen::Matrix3d JJt = J * J.transpose() + damping_ * Eigen::Matrix3d::Identity();
      a -= J.transpose() * JJt.ldlt().solve(r);
    }
    const double peak = a.cwiseAbs().maxCoeff();
    if (peak > 1.0) a /= peak;
    model.set_gripper(a, target.gripper);
    return a;
  }

 private:
  double damping_;
  long iterations_;
  double tolerance_;
};

}  // namespace

LWM_PLUGIN(NewtonActionPlanner, "action", "newton", "1.0.0",
           "Damped Newton-Raphson on the controller variables through the action model's Jacobian",
           {"damping", "double", "1e-6", "Levenberg damping added to J*J^T"},
           {"iterations", "int", "4", "Newton iterations per action"},
           {"tolerance", "double", "1e-6", "stop when the predicted tool centre point is this close (m)"});
