// family/bare: one task, bare/point, without a physics world (Task::physics() is null), for the
// configure-time checks of stages that need one: feedback/fcl's sweep refuses it in prepare(),
// before any episode runs (tests/integration/cli_test.cpp).
#include <lwm/error.hpp>
#include <lwm/task.hpp>

#include <memory>

namespace {

class BarePoint final : public lwm::Task, public lwm::ActionModel {
 public:
  BarePoint() {
    spec_.family = "bare";
    spec_.name = "point";
    spec_.description = spec_.description_detailed = spec_.state_space = "a point without physics";
    spec_.horizon = 10;
    spec_.control_dt = 0.1;
    spec_.action_low = Eigen::VectorXd::Constant(3, -1.0);
    spec_.action_high = Eigen::VectorXd::Constant(3, 1.0);
  }
  const lwm::TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t) override {
    at_ = lwm::Vec3::Zero();
    return at_;
  }
  lwm::StepResult step(const lwm::Action& a) override {
    at_ += 0.01 * a.head<3>();
    lwm::StepResult r;
    r.obs = at_;
    return r;
  }
  lwm::State state() const override {
    lwm::State s;
    s.ee = at_;
    return s;
  }
  const lwm::ActionModel& action_model() const override { return *this; }
  int dim() const override { return 3; }
  lwm::Vec3 predict_tcp(const lwm::Action& a) const override { return at_ + 0.01 * a.head<3>(); }
  Eigen::MatrixXd jacobian(const lwm::Action&) const override { return 0.01 * Eigen::MatrixXd::Identity(3, 3); }
  void set_gripper(lwm::Action&, double) const override {}

 private:
  lwm::TaskSpec spec_;
  lwm::Vec3 at_ = lwm::Vec3::Zero();
};

class BareFamily final : public lwm::TaskFamily {
 public:
  BareFamily(const lwm::Params&, const lwm::HostContext&) {}
  std::vector<std::string> task_names() const override { return {"point"}; }
  std::unique_ptr<lwm::Task> make_task(const std::string& name) const override {
    if (name != "point") throw lwm::Error("family bare has one task, point, not '" + name + "'");
    return std::make_unique<BarePoint>();
  }
};

}  // namespace

LWM_PLUGIN(BareFamily, "family", "bare", "1.0.0", "one task without a physics world");
