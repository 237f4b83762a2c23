#include <lwm/episode_runner.hpp>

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

EpisodeRunner::EpisodeRunner(Task& task, Stages stages, RunConfig run)
    : task_(task), stages_(std::move(stages)), run_(run) {}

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
      program_.error = "world model: " + reply.error;
      return program_;
    }
    program_.origin = reply.program.origin;
    program_.source = reply.program.source;
    CompileResult compiled = stages_.codespace->compile(reply.program, task_.spec());
    if (!compiled.ok()) {
      program_.error = "code space: " + compiled.feedback;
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

}  // namespace

EpisodeRecord EpisodeRunner::run_episode(int index, EpisodeTransitions* transitions) {
  const auto t0 = std::chrono::steady_clock::now();
  EpisodeRecord rec;
  rec.index = index;
  rec.seed = episode_seed(run_.seed, index);
  try {
    Eigen::VectorXd obs = task_.reset(rec.seed);
    State s = task_.state();
    rec.goal = s.goal;
    rec.executed.push_back(s.ee);
    if (!fn_) {
      rec.status = "program_error";
      rec.feedback = program_.error.empty() ? "no compiled program (prepare() not called)" : program_.error;
      rec.wall_s = seconds_since(t0);
      return rec;
    }
    CallResult call = fn_->call(s);
    if (!call.ok) {
      rec.status = "program_error";
      rec.feedback = call.feedback;
      rec.wall_s = seconds_since(t0);
      return rec;
    }
    rec.waypoints = static_cast<int>(call.waypoints.size());
    Trajectory subs = stages_.upsample->upsample(call.waypoints);
    if (subs.empty()) {
      rec.status = "stage_error";
      rec.feedback = "the upsampler returned no sub-states";
      rec.wall_s = seconds_since(t0);
      return rec;
    }
    rec.substates = static_cast<int>(subs.size());
    for (const auto& w : subs) rec.planned.push_back(w.ee);

    const int horizon = task_.spec().horizon;
    std::size_t i = 0;
    int steps_on = 0;
    rec.status = "failure";
    for (int t = 0; t < horizon; ++t) {
      const Waypoint& target = subs[i];
      const ActionModel& model = task_.action_model();
      Action a = stages_.action->plan(model, s, target);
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
      if (r.physics_fault) {
        rec.status = "physics_fault";
        rec.feedback = "the simulation became unstable at step " + std::to_string(t);
        break;
      }
      rec.success = r.success;  // without early termination, success is judged at the end
      if (r.success && run_.terminate_on_success) break;
      if (r.terminated || r.truncated) break;
      // Move on once the controller commands the sub-state (it has "reached" it in controller
      // space; the arm follows) and the gripper has settled, or after substate_steps.
      ++steps_on;
      if (i + 1 < subs.size()) {
        const ActionModel& now = task_.action_model();
        const Vec3 commanded = now.predict_tcp(Action::Zero(now.dim()));
        const bool at_ee = (commanded - target.ee).norm() <= run_.advance_tolerance;
        const bool at_grip = std::abs(s.gripper - target.gripper) < 0.15 || steps_on >= 10;
        if ((at_ee && at_grip) || steps_on >= run_.substate_steps) {
          ++i;
          steps_on = 0;
        }
      }
    }
    if (rec.success) rec.status = "success";
    else if (rec.status == "failure") rec.feedback = "the success rule did not hold at the end";
  } catch (const std::exception& e) {
    rec.status = "stage_error";
    rec.success = false;
    rec.feedback = e.what();
  }
  rec.wall_s = seconds_since(t0);
  return rec;
}

}  // namespace lwm
