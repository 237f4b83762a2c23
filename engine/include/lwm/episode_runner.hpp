#pragma once
// Algorithm 1 of the paper without learning (the "LWM" method): the world model writes one
// program per task; every episode calls it on that episode's initial state, upsamples the
// waypoints into sub-states, and the action planner turns each (state, next sub-state) pair into
// an action. Every stage call of an episode is guarded: a throw or a bad result (an upsampled plan
// that breaks its contract among them) is recorded as the episode's, never propagated.
#include <lwm/episode_observer.hpp>
#include <lwm/outcomes.hpp>
#include <lwm/pipeline.hpp>
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace lwm {

struct Stages {
  std::shared_ptr<WorldModel> world_model;
  std::shared_ptr<CodeSpace> codespace;
  std::shared_ptr<Upsampler> upsample;
  std::shared_ptr<ActionPlanner> action;
  std::shared_ptr<FeedbackMonitor> feedback{};  ///< optional: without it, no checks and no replans
  std::shared_ptr<Replanner> replan{};          ///< optional: used only with a feedback stage
};

/// The program a world model wrote for the task, and how compiling it went.
struct ProgramRecord {
  bool ok = false;
  std::string origin, source, world_model_label;
  std::string error;  ///< world-model or compile failure, as feedback text
  int llm_calls = 0, cache_hits = 0;
};

/// One piece of feedback in an episode and what the replanner made of it.
struct FeedbackRecord {
  Feedback feedback;
  bool replanned = false;  ///< the replanner was called (a replanner exists, replans were left)
  bool replan_ok = false;  ///< it returned new waypoints, which the episode then followed
  std::string note;        ///< the replanner's note
  int waypoints = 0;       ///< how many new waypoints
  std::vector<Vec3> plan;  ///< the new upsampled end-effector path
  std::string program_origin;  ///< set when a new program replaced the old one
  double replan_s = 0.0;   ///< not deterministic
};

struct EpisodeRecord {
  int index = 0;
  std::uint64_t seed = 0;
  EpisodeStatus status = EpisodeStatus::failure;
  bool success = false;
  int length = 0;
  double ret = 0.0;
  int waypoints = 0, substates = 0;
  std::string feedback;        ///< why it failed, when it did
  std::vector<Vec3> planned;   ///< the program's upsampled end-effector path (replans: records)
  std::vector<Vec3> executed;  ///< tool-centre-point positions, one per step, from the reset on
  Vec3 goal = Vec3::Zero();
  std::vector<FeedbackRecord> feedback_records;  ///< in order; at most kMaxFeedbackRecords
  int feedback_count = 0;      ///< feedback seen, recorded or not
  int replans = 0, replans_ok = 0;  ///< replanner calls, and those that returned a new plan
  int llm_calls = 0, cache_hits = 0;  ///< of the replanner (the first program's are in ProgramRecord)
  double wall_s = 0.0;         ///< not deterministic; excluded when comparing runs
  static constexpr int kMaxFeedbackRecords = 32;
};

/// Upsamples `waypoints` with `upsampler` and checks the result against the contract of Upsampled
/// (stage.hpp). A plan that breaks it throws lwm::Error naming the plugin (plugin_of), since
/// feedback and replanning would otherwise act on wrong waypoints without a word.
Upsampled upsample_checked(const std::shared_ptr<Upsampler>& upsampler, const Trajectory& waypoints);

/// Episode seeds derive from the run seed and the episode index (splitmix64).
std::uint64_t episode_seed(std::uint64_t run_seed, int index);

class EpisodeRunner {
 public:
  /// Configure time: the feedback stage, when there is one, checks that it can watch `task`
  /// (FeedbackMonitor::prepare), and its lwm::ParamError or lwm::Error propagates.
  EpisodeRunner(Task& task, Stages stages, RunConfig run);
  /// Asks the world model for the task's program and compiles it. Once per task.
  const ProgramRecord& prepare();
  /// Runs one episode with the compiled program (prepare() first). With `transitions`, also
  /// records every step for the replay buffers; with `observer`, tells it every reset, plan, step
  /// and feedback (lwm/episode_observer.hpp).
  EpisodeRecord run_episode(int index, EpisodeTransitions* transitions = nullptr,
                            EpisodeObserver* observer = nullptr);
  /// The compiled program, upsampler and action planner as an oracle on the runner's task, with
  /// the runner's feedback stage and replanner when it has them (PlannerOracle, stage.hpp); null
  /// when there is no compiled program. The oracle shares the runner's stages: use one of the two
  /// at a time.
  std::shared_ptr<PlannerOracle> oracle() const;

 private:
  Task& task_;
  Stages stages_;
  RunConfig run_;
  ProgramRecord program_;
  Program current_;  ///< the program fn_ was compiled from (a replanner may replace both)
  std::shared_ptr<TrajectoryFn> fn_;
};

}  // namespace lwm
