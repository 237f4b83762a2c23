// pick-place-{milk,bread,cereal,can} (robosuite pick_place.py, single-object mode;
// docs/robosuite.md, "Robosuite's definitions"): carry the object from bin1 into its own quadrant
// of bin2 and let go. Success: the object's centre is inside the quadrant (strictly, in its z range
// too), and the gripper is not holding it (the objects, ranges and release distance:
// task_ranges.hpp).
#include "panda_osc_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>

namespace lwm::robosuite {

namespace {

constexpr double kBinZ = 0.8;  // the bins' floor (the scenes')

class PickPlaceTask final : public PandaOscTask {
 public:
  PickPlaceTask(const FamilyOptions& family, const PickObject& o)
      : PandaOscTask(family, make_config(o)), o_(o) {
    body_ = require_body(o.name);
    const std::string name = o.name;
    const Vec3 c = quadrant_centre();
    describe(
        "Pick and place: pick the " + name + " up from the left bin (bin1) and put it down in "
        "its target quadrant of the right bin (bin2), then let go and move the gripper away.",
        "the centre of the " + name + ".",
        "the centre of the target quadrant at the height of the object's centre when it "
        "stands on bin2's floor, " + fmt(Vec3(c.x(), c.y(), kBinZ + o.half_height)) + ".",
        "Success: the " + name + "'s centre is inside x (" + fmt(o.quadrant_lo.x()) + ", " +
            fmt(o.quadrant_hi.x()) + "), y (" + fmt(o.quadrant_lo.y()) + ", " +
            fmt(o.quadrant_hi.y()) + "), z (" + fmt(o.quadrant_lo.z()) + ", " +
            fmt(o.quadrant_hi.z()) + ") and ee is more than " + fmt(kReleased) + " m from it "
        "(released). The " + name + " is " + o.shape + "; it stands upright (centre " +
            fmt(o.half_height) + " m above the floor) in bin1 within x " +
            fmt_interval(kBin1.x - kBin1.half_x, kBin1.x + kBin1.half_x) + ", y " +
            fmt_interval(kBin1.y - kBin1.half_y, kBin1.y + kBin1.half_y) + ". Both bins have "
            "floors at z = 0.8 and 0.06 m high walls (top "
        "z = 0.86): bin1 spans x [-0.095, 0.295], y [-0.495, -0.005]; bin2 x [-0.095, 0.295], "
        "y [0.035, 0.525]. Carry the object with its bottom above z = 0.89 between the bins. The "
        "pads are 0.05 m tall and end 0.01 m below ee, and the palm is 0.048 m above ee: grasp "
        "with ee 0.015 m below the object's centre, or higher, 0.045 m below its top, so that the "
        "palm stays above the object (ee at least z 0.815).");
  }

 private:
  static TaskConfig make_config(const PickObject& o) {
    TaskConfig c;
    c.name = std::string("pick-place-") + o.name;
    c.scene = std::string("scenes/robosuite/pick-place-") + o.name + ".xml";
    // ee at least 0.815: the finger tips 5 mm above the bin floors (pressed into them, a finger
    // can be forced past its limit)
    c.workspace = {{-0.1, -0.45, 0.815}, {0.3, 0.5, 1.2}};
    c.object_floor_z = 0.0;  // an object thrown out of the bins lands on the floor
    c.object = o.name;
    // pos, quat (xyzw), object relative to the eef: position (world axes), quaternion
    c.object_obs = 14;
    c.object_obs_low.resize(14);
    c.object_obs_high.resize(14);
    c.object_obs_low << -1.5, -1.5, 0.0, -1, -1, -1, -1, -2, -2, -2, -1, -1, -1, -1;
    c.object_obs_high << 1.5, 1.5, 2.5, 1, 1, 1, 1, 2, 2, 2, 1, 1, 1, 1;
    return c;
  }

  Vec3 quadrant_centre() const { return 0.5 * (o_.quadrant_lo + o_.quadrant_hi); }

  void reset_model(std::mt19937_64& rng) override {
    // Robosuite's ensure_object_boundary_in_range: the whole object inside the sampling range.
    const double x =
        uniform(rng, kBin1.x - kBin1.half_x + o_.radius, kBin1.x + kBin1.half_x - o_.radius);
    const double y =
        uniform(rng, kBin1.y - kBin1.half_y + o_.radius, kBin1.y + kBin1.half_y - o_.radius);
    const double yaw = uniform(rng, -o_.yaw_range, o_.yaw_range);
    place_free(body_, {x, y, kBinZ + o_.half_height}, yaw);
    const Vec3 c = quadrant_centre();
    goal_ = Vec3(c.x(), c.y(), kBinZ + o_.half_height);
  }

  Vec3 object_position() const override { return world().body_pose(body_).pos; }

  Eigen::VectorXd object_observation() const override {
    const Pose p = world().body_pose(body_);
    const Eigen::Quaterniond rel = tcp_orientation().conjugate() * p.rot;
    Eigen::VectorXd o(14);
    o << p.pos, p.rot.x(), p.rot.y(), p.rot.z(), p.rot.w(), p.pos - tcp(), rel.x(), rel.y(),
        rel.z(), rel.w();
    return o;
  }

  bool in_quadrant(const Vec3& p) const {
    return (p.array() > o_.quadrant_lo.array()).all() && (p.array() < o_.quadrant_hi.array()).all();
  }

  // Robosuite's staged reward: the best of reaching 0.1 (1 - tanh(10 d)), grasping 0.35,
  // lifting 0.35 + 0.15 (1 - tanh(15 max(z_target - z, 0))) with z_target = bin2 floor + 0.25, and
  // hovering 0.5 + 0.2 (1 - tanh(10 xy)) over the quadrant's centre while held; 1 on success.
  void evaluate(const Action&, StepResult& r) override {
    const Vec3 obj = object_position();
    const double d = (obj - tcp()).norm();
    const bool grasped = pads_touch(body_);
    r.success = in_quadrant(obj) && d > kReleased;
    const double xy = (obj - quadrant_centre()).head<2>().norm();
    const double reach = 0.1 * (1.0 - std::tanh(10.0 * d));
    const double grasp = grasped ? 0.35 : 0.0;
    const double lift =
        grasped ? 0.35 + 0.15 * (1.0 - std::tanh(15.0 * std::max(kBinZ + 0.25 - obj.z(), 0.0))) : 0.0;
    const double hover = grasped ? 0.5 + 0.2 * (1.0 - std::tanh(10.0 * xy)) : 0.0;
    r.reward = r.success ? 1.0 : std::max({reach, grasp, lift, hover});
    r.info["in_quadrant"] = in_quadrant(obj) ? 1.0 : 0.0;
    r.info["tcp_to_obj"] = d;
    r.info["obj_to_quadrant_centre_xy"] = xy;
    r.info["grasped"] = grasped ? 1.0 : 0.0;
  }

  const PickObject& o_;
  int body_ = -1;
};

}  // namespace

std::unique_ptr<Task> make_pick_place_milk(const FamilyOptions& family) {
  return std::make_unique<PickPlaceTask>(family, kMilk);
}
std::unique_ptr<Task> make_pick_place_bread(const FamilyOptions& family) {
  return std::make_unique<PickPlaceTask>(family, kBread);
}
std::unique_ptr<Task> make_pick_place_cereal(const FamilyOptions& family) {
  return std::make_unique<PickPlaceTask>(family, kCereal);
}
std::unique_ptr<Task> make_pick_place_can(const FamilyOptions& family) {
  return std::make_unique<PickPlaceTask>(family, kCan);
}

}  // namespace lwm::robosuite
