#pragma once
// What an episode does, step by step, for whoever wants to see it (the replay recorder,
// lwm/replay.hpp). EpisodeRunner::run_episode calls an observer when given one; every method has
// an empty default, and an observer never changes the episode.
#include <lwm/state.hpp>

namespace lwm {

class Task;
struct StepResult;
struct FeedbackRecord;

class EpisodeObserver {
 public:
  virtual ~EpisodeObserver();
  /// After the task's reset, before the first plan.
  virtual void reset(const Task& task) {}
  /// A plan the episode now follows: the program's first one (step 0) or a replan's, adopted
  /// after `step` steps.
  virtual void plan(const Task& task, const Trajectory& waypoints, const Trajectory& substates, int step) {}
  /// After the episode's step number `step` (0-based).
  virtual void stepped(const Task& task, int step, const StepResult& result) {}
  /// Feedback seen after `step` steps, with what the replanner made of it.
  virtual void feedback(const Task& task, const FeedbackRecord& record, int step) {}
};

}  // namespace lwm
