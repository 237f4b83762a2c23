#pragma once
// One small interface per pipeline stage (kinds.hpp lists them). A stage refuses a bad
// configuration at configure time, before any episode runs: its factory throws lwm::ParamError or
// lwm::Error for its parameters, and FeedbackMonitor::prepare for the task it is to watch. At run
// time stages return results with a status and a text for feedback. What a stage throws anyway
// at run time (a limit it has no result for, such as an upsampler asked for more sub-states than
// it makes, or a bug) ends that episode as a stage_error (engine/src/episode_runner.cpp); the run
// goes on.
#include <lwm/outcomes.hpp>
#include <lwm/plugin.hpp>
#include <lwm/state.hpp>
#include <lwm/task.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lwm {

/// Code written by a world model for a code space.
struct Program {
  std::string language = "lua";
  std::string source;
  std::string origin;  ///< where it came from, e.g. "reference:metaworld/reach.lua"
};

/// What a world model is asked.
struct ProgramRequest {
  TaskSpec task;
  State example;                 ///< one initial state, to show the model concrete numbers
  const Program* previous = nullptr;  ///< set when replanning
  std::string feedback;          ///< why the previous program failed (empty on the first call)
};

struct WorldModelReply {
  bool ok = false;
  Program program;
  std::string error;  ///< why no program came back (ok == false)
  int llm_calls = 0;
  int cache_hits = 0;
};

/// Slot "world_model": writes a program for a task.
class WorldModel : public Plugin {
 public:
  ~WorldModel() override;
  virtual WorldModelReply propose(const ProgramRequest& request) = 0;
  /// How results label the source of programs, e.g. "reference (offline stand-in for the LLM)".
  virtual std::string label() const = 0;
};

/// Result of calling a compiled program on one episode's initial state.
struct CallResult {
  bool ok = false;
  Trajectory waypoints;
  std::string feedback;  ///< on failure: a sentence for the world model
};

/// A compiled program. Calls are cheap (microseconds); not thread-safe.
class TrajectoryFn {
 public:
  virtual ~TrajectoryFn();
  /// Calls generate_trajectory(init_obj, goal, init_ee, init_gripper) and validates the result.
  virtual CallResult call(const State& initial) = 0;
};

struct CompileResult {
  std::shared_ptr<TrajectoryFn> fn;  ///< null on failure
  std::string feedback;              ///< on failure: a sentence for the world model
  bool ok() const { return fn != nullptr; }
};

/// Slot "codespace": turns program text into a callable trajectory function, sandboxed.
class CodeSpace : public Plugin {
 public:
  ~CodeSpace() override;
  /// `task` gives the bounds that returned waypoints are validated against. The returned function
  /// may outlive this code space and the host: a plugin ties it to its library
  /// (tie_to_library, plugin.hpp).
  virtual CompileResult compile(const Program& program, const TaskSpec& task) = 0;
};

/// An upsampled plan: the sub-states the action planner heads for in turn and, for each, the
/// index of the waypoint it stands for. Sub-state i "heads for" waypoint waypoint_of[i]: it lies
/// on the way from the waypoint before to that one (or is that one). Feedback names that
/// waypoint, and a replanner continues from it, so an upsampler that does not pass through every
/// waypoint (one that smooths corners away) still says where each sub-state belongs.
///
/// The contract, for W waypoints (upsample_contract_breach checks it; the engine checks every
/// plan it uses with upsample_checked, episode_runner.hpp, which names the plugin that broke it):
///  - substates.size() == waypoint_of.size();
///  - no sub-states exactly when there are no waypoints (W == 0);
///  - waypoint_of.front() == 0 and waypoint_of.back() == W - 1: the plan starts at the first
///    waypoint and ends heading for the last;
///  - every index lies in [0, W), and the indices never decrease.
struct Upsampled {
  Trajectory substates;
  std::vector<int> waypoint_of;
};

/// Why `plan` breaks the contract of Upsampled for `waypoints` waypoints (one sentence naming
/// the first breach), or "" when it keeps it.
std::string upsample_contract_breach(const Upsampled& plan, std::size_t waypoints);

/// Slot "upsample": densifies waypoints into sub-states.
class Upsampler : public Plugin {
 public:
  ~Upsampler() override;
  /// Keeps the contract of Upsampled. May throw lwm::Error for waypoints it cannot upsample
  /// (too many sub-states): that episode is then a stage_error.
  virtual Upsampled upsample(const Trajectory& waypoints) const = 0;
};

/// Slot "action": turns (current state, next sub-state) into an action of the task's space.
class ActionPlanner : public Plugin {
 public:
  ~ActionPlanner() override;
  virtual Action plan(const ActionModel& model, const State& now, const Waypoint& target) const = 0;
};

/// One environment transition, as the replay buffers hold it.
struct Transition {
  Eigen::VectorXd obs, action, next_obs;
  double reward = 0.0;
  bool terminated = false;  ///< the task itself ended: no bootstrapping from next_obs
  bool truncated = false;   ///< the horizon cut the episode: bootstrap through it
  bool success = false;     ///< the task's success rule held after this step
};
using EpisodeTransitions = std::vector<Transition>;

/// One evaluation of the deterministic policy.
struct LearningCurvePoint {
  long env_steps = 0;  ///< environment steps used so far, demonstrations included
  double success_rate = 0.0, mean_return = 0.0, mean_length = 0.0;
  int episodes = 0;    ///< evaluation episodes the means are over
};

/// The planner as an oracle for the learner (DAgger-style relabelling): whoever drives the task,
/// it follows along and says what the planner would do in the task's current state. With a
/// feedback stage in the pipeline it checks, watches and replans as the episode runner does, so
/// a dynamic task's obstacle is detoured around (docs/dynamic.md). One episode at a time, on the
/// learner's task; not thread-safe.
class PlannerOracle {
 public:
  virtual ~PlannerOracle();
  /// Right after the task's reset: calls the program on the task's state and upsamples the
  /// waypoints; with a feedback stage, checks the plan and lets the replanner repair it. False
  /// when there is no plan for this state (action() is then empty). A program that fails is not
  /// sent to the replanner here (the runner's episodes do that).
  virtual bool begin_episode() = 0;
  /// The planner's action in the task's current state, toward the sub-state it is on.
  virtual std::optional<Action> action() = 0;
  /// After every task step, with that step's result: moves on to the next sub-state by the
  /// episode runner's rule; with a feedback stage, first watches the step and, on feedback, lets
  /// the replanner replace the plan (at most run.max_replans times per episode), as the runner does.
  virtual void stepped(const StepResult& result) = 0;
  /// The end-effector positions of this episode's sub-states (empty without a plan).
  virtual std::vector<Vec3> planned() const = 0;
};

struct LearnRequest {
  Task* task = nullptr;  ///< to interact with and to evaluate on
  /// The planner (program, upsampler, action planner) as an oracle on `task`; null when the
  /// pipeline has no planner stages or the program did not compile.
  std::shared_ptr<PlannerOracle> oracle;
  /// The planner's executed episodes (the paper's D_p); empty for learning from scratch.
  std::vector<EpisodeTransitions> demonstrations;
  long budget = 0;             ///< environment steps in all, demonstrations included
  long used = 0;               ///< steps the demonstrations used
  std::uint64_t seed = 0;
  std::filesystem::path checkpoint_dir;  ///< empty: no checkpoints
  bool resume = false;                   ///< continue from the newest checkpoint in checkpoint_dir
  /// Called now and then (steps done, of budget) for progress display; may be empty.
  std::function<void(long steps, long budget, const std::string& status)> progress;
};

/// One episode of the trained policy from a fixed start, next to the planner's from the same
/// start: the end-effector paths the paper draws in x–z (its Fig. 4/5).
struct PolicyTrace {
  std::uint64_t seed = 0;          ///< the task's reset seed
  bool success = false;            ///< the deterministic policy's episode
  std::vector<Vec3> path;          ///< its tool-centre point, from the reset on
  std::vector<double> gripper;     ///< its gripper closure (State::gripper), from the reset on
  std::vector<Vec3> object;        ///< the task's object (State::obj), from the reset on
  std::vector<Action> actions;     ///< its actions, in the task's action box (one per step)
  std::vector<Vec3> planned;       ///< the planner's sub-states for this start (empty without a planner)
  std::vector<Vec3> planner_path;  ///< the planner executing them from the same start
  std::vector<double> planner_gripper;
  std::vector<Vec3> planner_object;
  std::vector<Action> planner_actions;
  bool planner_success = false;
};

struct LearnResult {
  bool ok = false;
  std::string error;
  std::vector<LearningCurvePoint> curve;
  long env_steps = 0, updates = 0;
  std::filesystem::path policy_file;        ///< the exported actor (loadable by Python PyTorch)
  std::map<std::string, double> stats;      ///< final losses, entropy coefficient, ...
  std::vector<PolicyTrace> traces;          ///< after training, on the first evaluation starts
};

/// Slot "learner": trains a policy from demonstrations and its own interaction.
class Learner : public Plugin {
 public:
  ~Learner() override;
  virtual LearnResult learn(const LearnRequest& request) = 0;
};

/// What the feedback stage saw go wrong, or about to go wrong.
struct Feedback {
  FeedbackKind kind = FeedbackKind::collision;
  int step = -1;      ///< episode step it was seen at; -1 before execution
  int waypoint = -1;  ///< index (into the current waypoints) of the waypoint being headed for
  std::vector<std::string> bodies;        ///< scene bodies involved, sorted
  std::map<std::string, double> numbers;  ///< measurements, e.g. "distance", "force", "depth"
  std::string text;   ///< one sentence for the LLM
};

/// Slot "feedback": watches a plan before and during execution. Not thread-safe; one episode at a
/// time. Returns feedback, or nothing when all is well.
class FeedbackMonitor : public Plugin {
 public:
  ~FeedbackMonitor() override;
  /// Configure time, once per task and before its first episode (EpisodeRunner's constructor):
  /// throws lwm::ParamError (naming the parameter) or lwm::Error when this monitor, as
  /// configured, cannot watch `task`, e.g. a sweep through a task without a physics world or a
  /// gripper body the task's scene lacks. The task may not have been reset yet.
  virtual void prepare(const Task& task) = 0;
  /// After the task's reset, before the first check_plan; only for a task prepare() accepted.
  /// Does not throw for anything prepare() could have found.
  virtual void begin_episode(const Task& task) = 0;
  /// Before executing `plan` (upsampled, from the current state on); called again for every
  /// replanned path.
  virtual std::optional<Feedback> check_plan(const Task& task, const Upsampled& plan) = 0;
  /// After every step: `result` of task.step, the commanded sub-state `target` (index `substate`
  /// of the last checked plan), `step` the episode step.
  virtual std::optional<Feedback> watch(const Task& task, const StepResult& result,
                                        const Waypoint& target, int step, int substate) = 0;
};

/// What a replanner is asked: fix the rest of the plan from the current state.
struct ReplanRequest {
  const Task& task;
  State now;                     ///< the task's state now
  const Trajectory& waypoints;   ///< the current waypoints (empty when the program itself failed)
  int at_waypoint;               ///< the waypoint the robot is heading for
  const Feedback& feedback;
  WorldModel* world_model;       ///< may be null
  CodeSpace* codespace;          ///< may be null
  const Program* program;        ///< the program that produced `waypoints`; may be null
};

struct ReplanResult {
  bool ok = false;
  Trajectory waypoints;  ///< the new remaining waypoints, starting at `now`
  /// Set when a new program replaced the old one: later episodes use it.
  std::shared_ptr<TrajectoryFn> fn;
  Program program;       ///< the new program (with fn)
  std::string note;      ///< what was done, or why nothing could be
  int llm_calls = 0, cache_hits = 0;
};

/// Slot "replan": repairs a plan after feedback. Returns ok == false rather than throwing.
class Replanner : public Plugin {
 public:
  ~Replanner() override;
  virtual ReplanResult replan(const ReplanRequest& request) = 0;
};

}  // namespace lwm
