#pragma once
// The part every Meta-World task shares (docs/metaworld-definitions.md): the
// Sawyer-like arm with its two-claw hand driven by end-effector deltas, the table, the 50-iteration
// hand settling on reset, the 39-D observation, the horizon; the control step and state() are
// ArmTask's (lwm/arm_task.hpp). A task adds its scene file, how it samples objects and goal, and
// its reward (Meta-World's 0-10 scale) and success rule (ArmTask::evaluate).
#include <lwm/arm_task.hpp>
#include <lwm/controllers.hpp>
#include <lwm/physics.hpp>
#include <lwm/task.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>

namespace lwm::metaworld {

/// The obstacle of a dynamic-environment variant (`<task>-dynamic`, docs/dynamic.md): a static
/// panel, part of the scene (physics and the FCL mirror see it), parked under the table until it
/// appears across one leg of the base task's reference path while the episode runs.
struct DynamicObstacle {
  /// The leg to block, from the state after the reset: the panel appears once the tcp has come
  /// within `arrive` of `from` (plus a seeded delay of 0-3 steps), halfway (seeded 0.45-0.55)
  /// between the tcp and `to`, facing the tcp, with a seeded offset of up to 2 cm in its plane.
  std::function<void(const State& initial, Vec3& from, Vec3& to)> leg;
  double arrive = 0.03;       ///< m
  double min_length = 0.17;   ///< m of the leg left; shorter: no obstacle this episode
  Vec3 half_size{0.1, 0.015, 0.1};  ///< panel half extents; its thin side (y) faces the tcp
};

/// Family-wide options (from the family plugin's Params).
struct FamilyOptions {
  std::filesystem::path assets;
  bool partially_observable = false;  ///< zero the goal in observations (Meta-World ML mode)
  /// The contact options every task's world starts from (torsional_friction, rolling_friction,
  /// contact_erp); the task sets the rest.
  PhysicsOptions physics;
  double finger_force = 60.0;  ///< N: the most each claw's servo pushes with (docs/metaworld.md)
  /// Set by the family for a task's dynamic variant: the task is then named `<name>-dynamic`.
  std::function<DynamicObstacle()> dynamic;
};

/// A second object in the observation (slots 11:18): Meta-World's `_get_pos_objects` and
/// `_get_quat_objects` beyond the first object, e.g. stick-push's thermos.
struct SecondObject {
  Vec3 pos = Vec3::Zero();                                 ///< observation 11:14
  Eigen::Vector4d quat_xyzw = Eigen::Vector4d::Zero();     ///< observation 14:18, x y z w
};

/// What differs between tasks in the shared part.
struct TaskConfig {
  std::string name;                     ///< e.g. "reach"
  std::string scene;                    ///< relative to the assets folder
  Vec3 hand_init{0.0, 0.6, 0.2};        ///< hand_init_pos
  Box hand_box{{-0.5, 0.40, 0.05}, {0.5, 1.0, 0.5}};  ///< mocap box for the hand
  Box goal_space;                       ///< declared goal bounds (observation)
  double object_floor_z = 0.0;          ///< TaskSpec::object_floor_z (below 0: a hole)
  std::string object = "puck";          ///< body reported as obs object 1 and State::obj
  std::string description, description_detailed;
};

class SawyerXyzTask : public ArmTask {
 public:
  static constexpr int kHorizon = 500;
  static constexpr int kFrameSkip = 5;
  static constexpr double kTimestep = 0.0025;
  static constexpr double kActionScale = 0.01;
  static constexpr int kSettleIterations = 50;

  SawyerXyzTask(const FamilyOptions& family, TaskConfig config);
  ~SawyerXyzTask() override;

  const TaskSpec& spec() const override { return spec_; }
  Eigen::VectorXd reset(std::uint64_t seed) override;

 protected:
  /// Places objects and sets goal_ for a new episode; the hand settles afterwards.
  virtual void reset_model(std::mt19937_64& rng) = 0;
  /// Observation object 1 and State::obj (default: the position of config.object).
  Vec3 object_position() const override;
  virtual Eigen::Quaterniond object_orientation() const;
  /// Observation 11:18: the task's second object. None by default, and the slots stay zero, as
  /// Meta-World's do for a task with one object; a dynamic variant's panel takes the slots before
  /// this is asked (docs/dynamic.md). State (and so a program) does not carry it.
  virtual std::optional<SecondObject> second_object() const { return std::nullopt; }

  PhysicsWorld& world() { return *world_; }
  const PhysicsWorld& world() const { return *world_; }
  const TaskConfig& config() const { return config_; }
  Vec3 tcp() const { return arm_->tcp_position(); }
  Vec3 hand() const { return arm_->hand_position(); }
  Vec3 init_tcp() const { return init_tcp_; }
  /// Uniform in [lo, hi] per axis, from the episode's generator, identical on every platform.
  static Vec3 uniform(std::mt19937_64& rng, const Vec3& lo, const Vec3& hi);
  /// Meta-World's object-and-goal draw: a point in `first`, then one in `second`, both drawn
  /// again while they are closer than `min_xy` in x-y.
  static std::pair<Vec3, Vec3> uniform_apart(std::mt19937_64& rng, const Box& first,
                                             const Box& second, double min_xy);
  /// Teleports scene body `name` (a free object, or a static body placed per episode) to `pos`,
  /// upright unless `rot` is given, at rest.
  void place_body(const std::string& name, const Vec3& pos,
                  const Eigen::Quaterniond& rot = Eigen::Quaterniond::Identity());
  /// Sets the state space text and the detailed description's shared geometry.
  void describe(const std::string& task_text, const std::string& task_geometry);
  /// Adds a scene body the gripper is meant to touch (TaskSpec::allowed_contacts), e.g. the
  /// fixture the task operates; the task object is allowed already.
  void allow_contact(const std::string& body) { spec_.allowed_contacts.push_back(body); }


 private:
  Eigen::VectorXd current_obs_part() const;  ///< the 18 values of one frame
  /// The 39-D observation: this frame, the one before, the goal; this frame becomes the one before.
  Eigen::VectorXd observe() override;
  /// Dynamic variants: places the obstacle when its time has come; info["obstacle"].
  void after_control_step(StepResult& r) override;
  void add_obstacle_body();                      ///< dynamic variants: the parked panel
  void draw_obstacle(std::mt19937_64& rng);      ///< its leg and seeded timing, per episode
  void maybe_place_obstacle();                   ///< after each step

  struct ObstacleEpisode {
    Vec3 from = Vec3::Zero(), to = Vec3::Zero();
    int delay = 0, waited = 0;
    double fraction = 0.5, offset_u = 0.0, offset_v = 0.0;
    bool pending = false, placed = false;
  };
  DynamicObstacle dynamic_;
  ObstacleEpisode obstacle_episode_;
  int obstacle_ = -1;

  FamilyOptions family_;
  TaskConfig config_;
  TaskSpec spec_;
  SceneDesc scene_;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<Arm> arm_;
  std::unique_ptr<EndEffectorDeltaController> controller_;
  Eigen::VectorXd q_init_;
  Eigen::VectorXd previous_;
  Vec3 init_tcp_ = Vec3::Zero();
  int object_ = -1, right_claw_ = -1, left_claw_ = -1;
};

}  // namespace lwm::metaworld
