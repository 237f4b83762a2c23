#include <lwm/episode_runner.hpp>
#include <lwm/error.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/text_limits.hpp>

#include <chrono>
#include <cmath>
#include <exception>

namespace lwm {

std::uint64_t episode_seed(std::uint64_t run_seed, int index) {
  std::uint64_t z = run_seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(index) + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Upsampled upsample_checked(const std::shared_ptr<Upsampler>& upsampler, const Trajectory& waypoints) {
  Upsampled plan = upsampler->upsample(waypoints);
  const std::string breach = upsample_contract_breach(plan, waypoints.size());
  if (breach.empty()) return plan;
  const PluginInfo* info = plugin_of(upsampler);
  const std::string who = info != nullptr ? "plugin " + info->id() + " (" + info->path.string() + ")" : "the upsample stage";
  throw Error(who + " broke the upsampler's contract (Upsampled, engine/include/lwm/stage.hpp) on " +
              std::to_string(waypoints.size()) + " waypoints: " + breach + ". This is a bug of the " +
              (info != nullptr ? "plugin" : "stage") + ": feedback and replanning cannot use its plan");
}

EpisodeRunner::EpisodeRunner(Task& task, Stages stages, RunConfig run)
    : task_(task), stages_(std::move(stages)), run_(run) {
  if (stages_.feedback) stages_.feedback->prepare(task_);
}

const ProgramRecord& EpisodeRunner::prepare() {
  program_ = ProgramRecord{};
  try {
    program_.world_model_label = stages_.world_model->label();
    ProgramRequest req;
    req.task = task_.spec();
    task_.reset(episode_seed(run_.seed, 0));
    req.example = task_.state();
    WorldModelReply reply = stages_.world_model->propose(req);
    program_.llm_calls = reply.llm_calls;
    program_.cache_hits = reply.cache_hits;
    if (!reply.ok) {
      program_.error = capped_text("world model: " + reply.error, kMaxFeedbackBytes);
      return program_;
    }
    program_.origin = reply.program.origin;
    program_.source = reply.program.source;
    current_ = reply.program;
    CompileResult compiled = stages_.codespace->compile(reply.program, task_.spec());
    if (!compiled.ok()) {
      program_.error = capped_text("code space: " + compiled.feedback, kMaxFeedbackBytes);
      return program_;
    }
    fn_ = compiled.fn;
    program_.ok = true;
  } catch (const std::exception& e) {
    program_.error = std::string("stage error while preparing the program: ") + e.what();
  }
  return program_;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The end-effector positions of a plan's sub-states.
std::vector<Vec3> ee_path(const Upsampled& plan) {
  const Trajectory& subs = plan.substates;
  std::vector<Vec3> out;
  out.reserve(subs.size());
  for (const auto& w : subs) out.push_back(w.ee);
  return out;
}

/// Whether the controller commands `target`'s position (it has "reached" it in controller space;
/// the arm follows).
bool at_hand(const Task& task, const Waypoint& target, const RunConfig& run) {
  const ActionModel& model = task.action_model();
  const Vec3 commanded = model.predict_tcp(Action::Zero(model.dim()));
  return (commanded - target.ee).norm() <= run.advance_tolerance;
}
/// Whether the gripper has settled at `target`'s closure (within 0.15).
bool at_grip(const Task& task, const Waypoint& target) { return std::abs(task.state().gripper - target.gripper) < 0.15; }

/// Where an episode is in its sub-states, and the rule for moving on: the runner's and the
/// planner oracle's.
struct SubstateProgress {
  std::size_t i = 0;       ///< the sub-state the planner acts toward
  int steps_on = 0;        ///< steps made on it
  double grip_before = 0;  ///< the gripper's closure before the last step

  void before_step(const Task& task) { grip_before = task.state().gripper; }
  /// After a step toward subs[i]: moves on once the hand is there and the gripper has settled,
  /// or after run.substate_steps. The gripper has settled at its closure, after
  /// run.gripper_steps, or (run.gripper_still > 0) once it moved less than gripper_still in the
  /// last step while its closure asked lies on the same side of where it is as the closure the
  /// sub-state before asked: pads pushed the way they already were, stopped on an object.
  void stepped(const Task& task, const Trajectory& subs, const RunConfig& run) {
    ++steps_on;
    if (i + 1 >= subs.size()) return;
    const Waypoint& target = subs[i];
    const double g = task.state().gripper;
    const bool still = run.gripper_still > 0 && i > 0 && (target.gripper - g) * (subs[i - 1].gripper - g) > 0 &&
                       std::abs(g - grip_before) < run.gripper_still;
    const bool settled = at_grip(task, target) || still || steps_on >= run.gripper_steps;
    if ((at_hand(task, target, run) && settled) || steps_on >= run.substate_steps) {
      ++i;
      steps_on = 0;
    }
  }
};

/// Asks `replanner` to repair `waypoints` after `feedback`, the robot heading for waypoint
/// `at_waypoint`; a throw becomes a failed result whose note says so.
ReplanResult ask_replanner(Replanner& replanner, const Stages& stages, Task& task, const Trajectory& waypoints,
                           int at_waypoint, const Feedback& feedback, const Program* program) {
  try {
    const State now = task.state();
    ReplanRequest req{task, now, waypoints, at_waypoint, feedback, stages.world_model.get(), stages.codespace.get(),
                      program};
    return replanner.replan(req);
  } catch (const std::exception& e) {
    ReplanResult result;
    result.note = std::string("the replanner threw: ") + e.what();
    return result;
  }
}

/// The program of `p` for a replan request: null when there is none.
const Program* program_or_null(const Program& p) { return p.source.empty() && p.origin.empty() ? nullptr : &p; }

/// The runner's planner as an oracle (PlannerOracle, stage.hpp): the same program, sub-states
/// and rule for moving on, and with a feedback stage the same checks, watches and replans as
/// run_episode, so that driving the task with its actions repeats the runner's episode.
class RunnerOracle final : public PlannerOracle {
 public:
  RunnerOracle(Task& task, Stages stages, RunConfig run, std::shared_ptr<TrajectoryFn> fn, Program program)
      : task_(task), stages_(std::move(stages)), run_(run), fn_(std::move(fn)), program_(std::move(program)) {
    if (!stages_.feedback) stages_.replan = nullptr;  // the runner replans only on feedback
  }

  bool begin_episode() override {
    waypoints_.clear();
    plan_ = Upsampled{};
    at_ = SubstateProgress{};
    replans_ = 0;
    step_ = 0;
    try {
      if (stages_.feedback) stages_.feedback->begin_episode(task_);
      CallResult call = fn_->call(task_.state());
      if (call.ok) {
        waypoints_ = std::move(call.waypoints);
        plan_ = upsample_checked(stages_.upsample, waypoints_);
      }
      check_plan();
    } catch (const std::exception&) {
      plan_ = Upsampled{};
    }
    return !plan_.substates.empty();
  }
  std::optional<Action> action() override {
    if (plan_.substates.empty()) return std::nullopt;
    try {
      at_.before_step(task_);
      return stages_.action->plan(task_.action_model(), task_.state(), plan_.substates[at_.i]);
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  void stepped(const StepResult& result) override {
    if (plan_.substates.empty()) return;
    const int t = step_++;
    try {
      if (stages_.feedback) {
        std::optional<Feedback> f = stages_.feedback->watch(task_, result, plan_.substates[at_.i], t, static_cast<int>(at_.i));
        if (f) {
          const int wp = at_.i < plan_.waypoint_of.size() ? plan_.waypoint_of[at_.i] : 0;
          if (f->step < 0) f->step = t;
          if (f->waypoint < 0) f->waypoint = wp;
          if (repair(std::move(*f), wp)) {
            check_plan();
            at_ = SubstateProgress{};
            return;
          }
        }
      }
      at_.stepped(task_, plan_.substates, run_);
    } catch (const std::exception&) {
      plan_ = Upsampled{};  // as a stage error ends the runner's episode: no more actions
    }
  }
  std::vector<Vec3> planned() const override { return ee_path(plan_); }

 private:
  /// run_episode's check before executing a plan, and of every replacement in turn.
  void check_plan() {
    while (stages_.feedback && !plan_.substates.empty()) {
      std::optional<Feedback> f = stages_.feedback->check_plan(task_, plan_);
      if (!f) return;
      const int wp = plan_.waypoint_of.empty() ? 0 : plan_.waypoint_of.front();
      if (f->waypoint < 0) f->waypoint = plan_.waypoint_of.empty() ? -1 : wp;
      if (!repair(std::move(*f), wp)) return;
    }
  }
  /// While replans are left, asks the replanner; true when the plan was replaced.
  bool repair(Feedback f, int at_waypoint) {
    if (!stages_.replan || replans_ >= run_.max_replans) return false;
    ++replans_;
    cap_text(f.text, kMaxFeedbackBytes);
    ReplanResult r = ask_replanner(*stages_.replan, stages_, task_, waypoints_, at_waypoint, f, program_or_null(program_));
    if (!r.ok || r.waypoints.empty()) return false;
    waypoints_ = std::move(r.waypoints);
    plan_ = upsample_checked(stages_.upsample, waypoints_);
    if (r.fn) {  // later episodes use the repaired program too, as the runner's do
      fn_ = r.fn;
      program_ = r.program;
    }
    return true;
  }

  Task& task_;
  Stages stages_;
  RunConfig run_;
  std::shared_ptr<TrajectoryFn> fn_;
  Program program_;
  Trajectory waypoints_;
  Upsampled plan_;  ///< of waypoints_
  SubstateProgress at_;
  int replans_ = 0, step_ = 0;
};

}  // namespace

EpisodeRecord EpisodeRunner::run_episode(int index, EpisodeTransitions* transitions, EpisodeObserver* observer) {
  const auto t0 = std::chrono::steady_clock::now();
  EpisodeRecord rec;
  rec.index = index;
  rec.seed = episode_seed(run_.seed, index);
  try {
    Eigen::VectorXd obs = task_.reset(rec.seed);
    State s = task_.state();
    rec.goal = s.goal;
    rec.executed.push_back(s.ee);
    FeedbackMonitor* monitor = stages_.feedback.get();
    Replanner* replanner = monitor != nullptr ? stages_.replan.get() : nullptr;
    if (monitor != nullptr) monitor->begin_episode(task_);
    if (observer != nullptr) observer->reset(task_);
    int steps_done = 0;  // what the observer is told plans and feedback came after

    Trajectory waypoints;
    Upsampled plan;  // of `waypoints`
    const Trajectory& subs = plan.substates;
    const std::vector<int>& waypoint_of = plan.waypoint_of;
    auto upsample = [&]() {
      plan = upsample_checked(stages_.upsample, waypoints);
      if (observer != nullptr && !subs.empty()) observer->plan(task_, waypoints, subs, steps_done);
    };
    // Records feedback and, while replans are left, asks the replanner; true when the plan was
    // replaced (waypoints and plan then hold the new one).
    auto handle = [&](Feedback f, int at_waypoint) {
      ++rec.feedback_count;
      FeedbackRecord fr;
      fr.feedback = std::move(f);
      cap_text(fr.feedback.text, kMaxFeedbackBytes);  // it may quote a program's error
      if (replanner != nullptr && rec.replans < run_.max_replans) {
        const auto r0 = std::chrono::steady_clock::now();
        fr.replanned = true;
        ++rec.replans;
        ReplanResult result =
            ask_replanner(*replanner, stages_, task_, waypoints, at_waypoint, fr.feedback, program_or_null(current_));
        rec.llm_calls += result.llm_calls;
        rec.cache_hits += result.cache_hits;
        fr.note = capped_text(result.note, kMaxNoteBytes);
        if (result.ok && !result.waypoints.empty()) {
          waypoints = std::move(result.waypoints);
          upsample();  // waypoints, so sub-states (the contract)
          fr.replan_ok = true;
          ++rec.replans_ok;
          fr.waypoints = static_cast<int>(waypoints.size());
          fr.plan = ee_path(plan);
          if (result.fn) {
            fn_ = result.fn;  // later episodes use the repaired program too
            current_ = result.program;
            fr.program_origin = result.program.origin;
          }
        } else if (result.ok) {
          fr.note += " (no waypoints came back)";
        }
        fr.replan_s = seconds_since(r0);
      }
      const bool replaced = fr.replan_ok;
      if (observer != nullptr) observer->feedback(task_, fr, steps_done);
      if (static_cast<int>(rec.feedback_records.size()) < EpisodeRecord::kMaxFeedbackRecords)
        rec.feedback_records.push_back(std::move(fr));
      return replaced;
    };
    // Before executing a plan: check it, and check every replacement in turn.
    auto check_plan = [&]() {
      while (monitor != nullptr && !subs.empty()) {
        std::optional<Feedback> f = monitor->check_plan(task_, plan);
        if (!f) return;
        if (f->waypoint < 0) f->waypoint = waypoint_of.empty() ? -1 : waypoint_of.front();
        if (!handle(std::move(*f), waypoint_of.empty() ? 0 : waypoint_of.front())) return;
      }
    };

    std::string program_failure;
    if (!fn_) {
      program_failure = program_.error.empty() ? "no compiled program (prepare() not called)" : program_.error;
    } else {
      CallResult call = fn_->call(s);
      if (call.ok) waypoints = std::move(call.waypoints);
      else program_failure = capped_text(call.feedback, kMaxFeedbackBytes);
    }
    if (!program_failure.empty()) {
      // A replanner (an LLM) may write a program that works; without one this is the end.
      bool fixed = false;
      if (replanner != nullptr) {
        Feedback f;
        f.kind = FeedbackKind::program;
        f.text = program_failure;
        fixed = handle(std::move(f), 0);
      }
      if (!fixed) {
        rec.status = EpisodeStatus::program_error;
        rec.feedback = program_failure;
        rec.wall_s = seconds_since(t0);
        return rec;
      }
    } else {
      upsample();
    }
    rec.waypoints = static_cast<int>(waypoints.size());
    if (subs.empty()) {
      rec.status = EpisodeStatus::stage_error;
      rec.feedback = "the program returned no waypoints, so there are no sub-states to follow";
      rec.wall_s = seconds_since(t0);
      return rec;
    }
    rec.substates = static_cast<int>(subs.size());
    rec.planned = ee_path(plan);
    check_plan();

    const int horizon = task_.spec().horizon;
    SubstateProgress at;
    rec.status = EpisodeStatus::failure;
    for (int t = 0; t < horizon; ++t) {
      const Waypoint& target = subs[at.i];
      const ActionModel& model = task_.action_model();
      Action a = stages_.action->plan(model, s, target);
      at.before_step(task_);
      StepResult r = task_.step(a);
      if (transitions != nullptr)
        transitions->push_back({obs, a, r.obs, r.reward,
                                r.terminated || r.physics_fault || (r.success && run_.terminate_on_success),
                                r.truncated || t + 1 == horizon, r.success});
      obs = r.obs;
      ++rec.length;
      rec.ret += r.reward;
      s = task_.state();
      rec.executed.push_back(s.ee);
      steps_done = t + 1;
      if (observer != nullptr) observer->stepped(task_, t, r);
      if (r.physics_fault) {
        rec.status = EpisodeStatus::physics_fault;
        rec.feedback = "the simulation became unstable at step " + std::to_string(t);
        break;
      }
      rec.success = r.success;  // without early termination, success is judged at the end
      if (r.success && run_.terminate_on_success) break;
      if (r.terminated || r.truncated) break;
      if (monitor != nullptr) {
        std::optional<Feedback> f = monitor->watch(task_, r, target, t, static_cast<int>(at.i));
        if (f) {
          const int wp = at.i < waypoint_of.size() ? waypoint_of[at.i] : 0;
          if (f->step < 0) f->step = t;
          if (f->waypoint < 0) f->waypoint = wp;
          if (handle(std::move(*f), wp)) {
            check_plan();
            at = SubstateProgress{};
            continue;
          }
        }
      }
      at.stepped(task_, subs, run_);
    }
    if (rec.success) rec.status = EpisodeStatus::success;
    else if (rec.status == EpisodeStatus::failure) rec.feedback = "the success rule did not hold at the end";
  } catch (const std::exception& e) {
    rec.status = EpisodeStatus::stage_error;
    rec.success = false;
    rec.feedback = capped_text(e.what(), kMaxFeedbackBytes);
  }
  rec.wall_s = seconds_since(t0);
  return rec;
}

std::shared_ptr<PlannerOracle> EpisodeRunner::oracle() const {
  if (!fn_) return nullptr;
  return std::make_shared<RunnerOracle>(task_, stages_, run_, fn_, current_);
}

}  // namespace lwm
