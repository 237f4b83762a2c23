#pragma once
// Replays: one episode as it ran, for the browser viewer (`lwm view`), the offscreen renderer
// (`lwm render`) and other tools. A replay holds every body's geometry once and, per control step,
// the pose of every body that moved, the tool-centre point, the plans (waypoints and sub-states),
// the feedback events and replans. The file format is in docs/replay-format.md.
#include <lwm/episode_observer.hpp>
#include <lwm/scene.hpp>
#include <lwm/stage.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace lwm {

class Task;
struct EpisodeRecord;

/// One body's look: its shapes (in the body frame), a colour and the role that chose it.
struct ReplayBody {
  std::string name;
  /// "robot" (an arm link), "gripper" (TaskSpec::gripper_bodies), "object" (a free body),
  /// "fixture" (a jointed scene body: door, drawer, button) or "static".
  std::string role;
  std::array<float, 4> rgba{0.7f, 0.7f, 0.7f, 1.0f};
  std::vector<Shape> shapes;  ///< type, size and pose are used; visual-only shapes included
};

/// A plan the episode followed from `step` on.
struct ReplayPlan {
  int step = 0;
  Trajectory waypoints, substates;
};

/// Feedback the episode met: what, when (after `step` steps; -1: before execution), where (the
/// tool-centre point then), and whether a replan replaced the plan.
struct ReplayEvent {
  std::string kind;  ///< to_string(FeedbackKind)
  int step = -1;
  int waypoint = -1;
  Vec3 where = Vec3::Zero();
  std::vector<std::string> bodies;
  std::map<std::string, double> numbers;
  std::string text, note;
  bool replanned = false, replan_ok = false;
};

struct Replay {
  std::string task;     ///< family/name
  std::string source;   ///< "planner" (an episode of the run) or "policy"/"planner-trace" (a learner trace)
  int episode = 0;      ///< the episode index, or the trace index
  std::uint64_t seed = 0;
  std::string status;   ///< to_string(EpisodeStatus), or "success"/"failure" for traces
  bool success = false;
  int length = 0;       ///< steps
  double ret = 0.0;
  int success_step = -1;  ///< the first step after which the success rule held; -1: never
  double control_dt = 0.0;
  Vec3 goal = Vec3::Zero();
  std::vector<ReplayBody> bodies;
  /// poses[k][b]: body b after k steps (k = 0 is the reset), length + 1 entries.
  std::vector<std::vector<Pose>> poses;
  std::vector<Vec3> ee;          ///< tool-centre point after k steps
  std::vector<double> gripper;   ///< gripper closure after k steps
  std::vector<double> reward;    ///< reward of step k (reward[0] = 0, the reset)
  std::vector<ReplayPlan> plans;
  std::vector<ReplayEvent> events;
};

/// The bodies of a task's physics world with their colours (roles as in ReplayBody); empty when the
/// task has no physics world.
std::vector<ReplayBody> replay_bodies(const Task& task);

/// Records one episode: pass it to EpisodeRunner::run_episode, then finish() with the record.
class ReplayRecorder final : public EpisodeObserver {
 public:
  void reset(const Task& task) override;
  void plan(const Task& task, const Trajectory& waypoints, const Trajectory& substates, int step) override;
  void stepped(const Task& task, int step, const StepResult& result) override;
  void feedback(const Task& task, const FeedbackRecord& record, int step) override;
  /// The replay, completed from the episode's record (status, success, return).
  Replay finish(const EpisodeRecord& record);

 private:
  void capture(const Task& task, double reward);
  Replay r_;
};

/// Replays a learner's evaluation trace on `task`: resets to the trace's seed and applies its
/// actions (the policy's, or with `planner` the planner's from the same start). Bit-identical
/// physics makes the poses those of the traced episode.
Replay replay_trace(Task& task, const PolicyTrace& trace, int index, bool planner);

/// Writes a replay file atomically (lwm/atomic_file.hpp). Throws lwm::Error.
void write_replay(const std::filesystem::path& file, const Replay& replay);
/// The bytes write_replay writes.
std::string encode_replay(const Replay& replay);
/// Reads a replay file; throws lwm::Error naming the file for a missing, truncated or foreign one.
Replay read_replay(const std::filesystem::path& file);
Replay decode_replay(const std::string& bytes, const std::string& what);

/// The replay files of a result folder (RESULT_DIR/replays/*.lwmr), episodes first, in order.
/// Throws lwm::Error with a hint at `lwm run --record` when there are none.
std::vector<std::filesystem::path> replay_files(const std::filesystem::path& result_dir);

/// The file name a replay gets in RESULT_DIR/replays.
std::string replay_file_name(const Replay& replay);

}  // namespace lwm
