// nut-assembly, nut-assembly-square, nut-assembly-round (robosuite nut_assembly.py: NutAssembly
// and its single-nut variants NutAssemblySquare and NutAssemblyRound; docs/robosuite.md,
// "Robosuite's definitions"): pick a nut up by its handle and put it down round its own peg,
// the square nut onto the square peg1 and the round nut onto the round peg2. Success: every nut
// of the task on its peg at once, the hand away from its centre (the nuts, pegs and thresholds:
// task_ranges.hpp). Grasps hold by pad friction alone.
//
// State::obj is a grip point on the current nut's handle (the first nut not on its peg, in
// robosuite's order: square, then round), and State::goal is where that point is when the nut
// rests on the table round its peg with its handle along the fingers: the pads square a gripped
// handle to them (on the grasp and the lift a nut turns by up to 13 degrees from where it lay and
// ends, in most episodes, within 3 degrees of the fingers' direction; docs/robosuite.md), the
// gripper does not turn, and so a program only has to carry obj to goal.
#include "panda_osc_task.hpp"
#include "task_ranges.hpp"
#include "tasks.hpp"

#include <lwm/error.hpp>
#include <lwm/text.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace lwm::robosuite {

namespace {

/// robosuite's lift stage aims at the table body's centre + 0.2: 0.025 below the top, + 0.2.
constexpr double kLiftTarget = 0.82 - 0.025 + 0.2;

/// Where a nut's point `along` metres out along its handle is, for a centre and a yaw.
Vec3 along_handle(const Vec3& centre, double yaw, double along) {
  return centre + along * Vec3(std::cos(yaw), std::sin(yaw), 0.0);
}

double yaw_of(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

class NutAssemblyTask final : public PandaOscTask {
 public:
  NutAssemblyTask(const FamilyOptions& family, const std::string& name,
                  std::vector<const NutSpec*> specs)
      : PandaOscTask(family, make_config(name, specs)) {
    for (const NutSpec* s : specs) {
      Nut n;
      n.spec = s;
      n.body = require_body(s->name);
      n.peg = require_body(s->peg);
      n.handle = world().site_id(std::string(s->name) + "_handle");
      n.grip = world().site_id(std::string(s->name) + "_grip");
      if (n.handle < 0 || n.grip < 0)
        throw Error("robosuite/" + name + ": the scene lacks " + s->name + "'s sites");
      if (!nuts_.empty()) allow_contact(s->name);
      nuts_.push_back(n);
    }
    describe_task(specs);
  }

 private:
  struct Nut {
    const NutSpec* spec = nullptr;
    int body = -1, peg = -1, handle = -1, grip = -1;
    Vec3 goal = Vec3::Zero();  ///< the grip point resting round the peg, handle along the fingers
  };

  static TaskConfig make_config(const std::string& name, const std::vector<const NutSpec*>& specs) {
    TaskConfig c;
    c.name = name;
    c.scene = "scenes/robosuite/" + name + ".xml";
    // ee at least 0.835: the finger tips 5 mm above the table (top 0.82); x up to 0.22, where
    // the Panda's tool still points straight down at the height of the pegs' tops.
    c.workspace = {{-0.3, -0.3, 0.835}, {0.22, 0.3, 1.25}};
    c.object_floor_z = 0.0;  // the table has no rim: a nut knocked off it lands on the floor
    // robosuite's 20 N per finger: at the family's 40 N the pads squeeze the 16-19 g nuts'
    // handles out of their grip (docs/robosuite.md).
    c.finger_force = 20.0;
    c.object = specs.front()->name;
    // Per nut, in robosuite's order of its observables: {nut}_to_eef_pos (nut - eef, world axes,
    // as the pick-place tasks), {nut}_to_eef_quat (xyzw), {nut}_pos, {nut}_quat (xyzw).
    const int n = static_cast<int>(specs.size());
    c.object_obs = 14 * n;
    c.object_obs_low.resize(14 * n);
    c.object_obs_high.resize(14 * n);
    for (int i = 0; i < n; ++i) {
      c.object_obs_low.segment<14>(14 * i) << -2, -2, -2, -1, -1, -1, -1, -1.5, -1.5, 0.0, -1, -1,
          -1, -1;
      c.object_obs_high.segment<14>(14 * i) << 2, 2, 2, 1, 1, 1, 1, 1.5, 1.5, 2.5, 1, 1, 1, 1;
    }
    return c;
  }

  void describe_task(const std::vector<const NutSpec*>& specs) {
    const bool both = specs.size() > 1;
    const double rest = kNuts.table_z + kNuts.half_thickness;
    std::string nuts, pegs;
    for (const NutSpec* s : specs) {
      const bool square = s == &kSquareNut;
      const std::string kind = square ? "square" : "round";
      nuts += std::string(nuts.empty() ? "" : " ") + "The " + kind + " nut (" + s->name + ") is " +
              s->shape + "; it rests on the table (centre z " + fmt(rest) + ") with its centre in "
              "x " + fmt_interval(kNuts.x_lo, kNuts.x_hi) + ", y " +
              fmt_interval(s->y_lo, s->y_hi) + ", its handle pointing towards the robot (-x, "
              "turned at most " +
              fmt(kNuts.yaw * 180 / M_PI, 0) + " degrees). Its grip point is " + fmt(s->grip, 3) +
              " m from its centre along the handle.";
      pegs += std::string(pegs.empty() ? "" : " ") + "The " + kind + " nut's peg (" + s->peg +
              ") is " +
              (square ? "a square post 0.032 m across" : "a round post of radius 0.02 m") +
              " standing at (" + fmt(s->peg_pos.x()) + ", " + fmt(s->peg_pos.y()) + ").";
    }
    const std::string rule =
        "a nut is on its peg when its centre is within " + fmt(kNuts.on_peg_xy) + " m of the peg's "
        "axis in x and in y, lower than z = " + fmt(kNuts.table_z + kNuts.below) + ", and ee is "
        "more than " + fmt(kReleased) + " m from the nut's centre";
    describe(
        both ? "Nut assembly: put each nut round its own peg - the square nut onto the square peg, "
               "the round nut onto the round peg - picking each up by its handle."
             : std::string("Nut assembly: pick the ") +
                   (specs.front() == &kSquareNut ? "square" : "round") +
                   " nut up by its handle and put it down round its peg.",
        both ? "the grip point on the handle of the first nut not yet on its peg (the square nut "
               "first, then the round one): a point on the handle's centre line, at the middle of "
               "its thickness, where closed fingers hold it clear of the nut's ring."
             : "the grip point on the nut's handle: a point on the handle's centre line, at the "
               "middle of its thickness, where closed fingers hold it clear of the nut's ring.",
        std::string("where the grip point is when ") + (both ? "that nut" : "the nut") +
            " rests on the table round its peg, centred on the peg's axis, with its handle along "
            "the fingers (gripped, the pads turn the handle square to them).",
        "Success: " + std::string(both ? "both nuts are on their pegs at once; " : "") + rule +
            ". " + nuts + " " + pegs + " The table's top is z = " + fmt(kNuts.table_z) +
            "; the pegs' tops are z = 0.95. The pads are 0.05 m tall and end 0.01 m below ee: grip "
            "with ee 0.005 m above obj (the finger tips 5 mm above the table), lift the nut until "
            "its bottom clears the pegs' tops (ee above z 0.995), carry obj over goal, lower it "
            "straight down round the peg to the table, and let go.");
    if (both)
      add_state_text(
          "- elements (the program's fifth argument): both nuts in that order, { {name = "
          "\"SquareNut\", obj = {x, y, z}, goal = {x, y, z}}, {name = \"RoundNut\", ...} }, obj "
          "each nut's grip point and goal where that point is once the nut rests round its peg.");
  }

  void reset_model(std::mt19937_64& rng) override {
    // robosuite's SequentialCompositeSampler: the square nut first, then the round one, each
    // uniform in its range, the round one drawn again while the two horizontal radii overlap.
    // The single-nut tasks draw both (robosuite places both, then clears the other away).
    auto draw = [&](const NutSpec& s) {
      return Vec3(uniform(rng, kNuts.x_lo, kNuts.x_hi), uniform(rng, s.y_lo, s.y_hi),
                  kNuts.table_z + kNuts.half_thickness);
    };
    const Vec3 square = draw(kSquareNut);
    const double square_yaw = M_PI + uniform(rng, -kNuts.yaw, kNuts.yaw);
    Vec3 round;
    do round = draw(kRoundNut);
    while ((round - square).head<2>().norm() <= kSquareNut.radius + kRoundNut.radius);
    const double round_yaw = M_PI + uniform(rng, -kNuts.yaw, kNuts.yaw);
    // The pads square a gripped handle to the fingers: the nut is carried with its handle along
    // the tcp's -x axis, whatever its yaw on the table (docs/robosuite.md).
    const double held_yaw = yaw_of(tcp_orientation()) + M_PI;
    for (Nut& n : nuts_) {
      const bool is_square = n.spec == &kSquareNut;
      const Vec3& at = is_square ? square : round;
      place_free(n.body, at, is_square ? square_yaw : round_yaw);
      const Vec3 peg = world().body_pose(n.peg).pos;
      n.goal = along_handle(Vec3(peg.x(), peg.y(), at.z()), held_yaw, n.spec->grip);
    }
    goal_ = nuts_.front().goal;
  }

  /// The first nut (robosuite's order) not on its peg; the last one when all are.
  std::size_t current() const {
    for (std::size_t i = 0; i < nuts_.size(); ++i)
      if (!on_peg(nuts_[i])) return i;
    return nuts_.size() - 1;
  }

  /// robosuite's on_peg and its release test (1 - tanh(10 d) < 0.6).
  bool on_peg(const Nut& n) const {
    const Vec3 c = world().body_pose(n.body).pos;
    const Vec3 peg = world().body_pose(n.peg).pos;
    return std::abs(c.x() - peg.x()) < kNuts.on_peg_xy &&
           std::abs(c.y() - peg.y()) < kNuts.on_peg_xy && c.z() < kNuts.table_z + kNuts.below &&
           (c - tcp()).norm() > kReleased;
  }

  /// Where a nut's grip point would be resting round its peg at its present yaw.
  Vec3 seated_grip(const Nut& n) const {
    const Vec3 peg = world().body_pose(n.peg).pos;
    const double yaw = yaw_of(world().body_pose(n.body).rot);
    return along_handle(Vec3(peg.x(), peg.y(), kNuts.table_z + kNuts.half_thickness), yaw,
                        n.spec->grip);
  }

  Vec3 object_position() const override { return world().site_position(nuts_[current()].grip); }

  std::vector<StateElement> elements() const override {
    std::vector<StateElement> out;
    if (nuts_.size() > 1)
      for (const Nut& n : nuts_)
        out.push_back(StateElement{n.spec->name, world().site_position(n.grip), n.goal});
    return out;
  }

  Eigen::VectorXd object_observation() const override {
    const Eigen::Quaterniond eef = tcp_orientation();
    Eigen::VectorXd o(14 * static_cast<int>(nuts_.size()));
    for (std::size_t i = 0; i < nuts_.size(); ++i) {
      const Pose p = world().body_pose(nuts_[i].body);
      const Eigen::Quaterniond rel = eef.conjugate() * p.rot;
      o.segment<14>(14 * static_cast<int>(i)) << p.pos - tcp(), rel.x(), rel.y(), rel.z(), rel.w(),
          p.pos, p.rot.x(), p.rot.y(), p.rot.z(), p.rot.w();
    }
    return o;
  }

  // robosuite's reward: one per nut on its peg, plus the best of its stages over the nuts not
  // yet on their pegs - reaching 0.1 (1 - tanh(10 d)) to the nearest handle site, grasping 0.35,
  // lifting 0.35 + 0.15 (1 - tanh(15 max(z_target - z, 0))) while grasped, hovering the lift
  // stage + 0.2 (1 - tanh(10 xy)) to the nut's peg - divided by the number of nuts (at most 1).
  void evaluate(const Action&, StepResult& r) override {
    int placed = 0;
    double reach_d = 1e9, lift_dz = 1e9, peg_xy = 1e9;
    bool grasped = false;
    std::size_t now_i = nuts_.size();  // as current(): the first nut not on its peg
    for (std::size_t i = 0; i < nuts_.size(); ++i) {
      const Nut& n = nuts_[i];
      const bool on = on_peg(n);
      r.info[std::string(n.spec->name) + "_on_peg"] = on ? 1.0 : 0.0;
      if (on) {
        ++placed;
        continue;
      }
      now_i = std::min(now_i, i);
      const Vec3 c = world().body_pose(n.body).pos;
      reach_d = std::min(reach_d, (world().site_position(n.handle) - tcp()).norm());
      grasped = grasped || pads_touch(n.body);
      lift_dz = std::min(lift_dz, std::max(kLiftTarget - c.z(), 0.0));
      peg_xy = std::min(peg_xy, (c - world().body_pose(n.peg).pos).head<2>().norm());
    }
    const bool active = placed < static_cast<int>(nuts_.size());
    const double reach = active ? 0.1 * (1.0 - std::tanh(10.0 * reach_d)) : 0.0;
    const double grasp = grasped ? 0.35 : 0.0;
    const double lift = grasped ? 0.35 + 0.15 * (1.0 - std::tanh(15.0 * lift_dz)) : 0.0;
    const double hover = active ? lift + 0.2 * (1.0 - std::tanh(10.0 * peg_xy)) : 0.0;
    r.success = !active;
    r.reward = (placed + std::max({reach, grasp, lift, hover})) / static_cast<double>(nuts_.size());
    const Nut& now = nuts_[std::min(now_i, nuts_.size() - 1)];
    goal_ = now.goal;
    r.info["grasped"] = grasped ? 1.0 : 0.0;
    r.info["tcp_to_handle"] = (world().site_position(now.handle) - tcp()).norm();
    r.info["nut_height"] = world().body_pose(now.body).pos.z() - kNuts.table_z;
    r.info["grip_to_seated"] = (world().site_position(now.grip) - seated_grip(now)).norm();
  }

  std::vector<Nut> nuts_;
};

}  // namespace

std::unique_ptr<Task> make_nut_assembly(const FamilyOptions& family) {
  return std::make_unique<NutAssemblyTask>(family, "nut-assembly",
                                           std::vector<const NutSpec*>{&kSquareNut, &kRoundNut});
}
std::unique_ptr<Task> make_nut_assembly_square(const FamilyOptions& family) {
  return std::make_unique<NutAssemblyTask>(family, "nut-assembly-square",
                                           std::vector<const NutSpec*>{&kSquareNut});
}
std::unique_ptr<Task> make_nut_assembly_round(const FamilyOptions& family) {
  return std::make_unique<NutAssemblyTask>(family, "nut-assembly-round",
                                           std::vector<const NutSpec*>{&kRoundNut});
}

}  // namespace lwm::robosuite
