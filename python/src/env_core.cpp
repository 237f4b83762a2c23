#include "env_core.hpp"

#include <lwm/kinds.hpp>

#include <cmath>
#include <random>

namespace lwm::py {

struct EnvCore::Planner {
  Stages stages;
  std::unique_ptr<EpisodeRunner> runner;
  ProgramRecord program;
  RunConfig run;
  std::shared_ptr<PlannerOracle> oracle;  ///< null when the program did not compile
  bool has_plan = false;                  ///< the oracle has a plan for this episode
};

namespace {

std::uint64_t random_seed() {
  std::random_device rd;
  return (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
}

/// The planner stages of a validated pipeline, created through the host (host_mutex() held);
/// with `feedback`, also its feedback and replan stages when it has them.
Stages planner_stages(const PipelineConfig& c, const std::string& pipeline, bool feedback = false) {
  if (c.stages.count(std::string(kind_name(PluginKind::world_model))) == 0)
    throw Error("pipeline '" + pipeline + "' has no planner stages (world_model, codespace, upsample, action)");
  PluginHost& h = host();
  Stages s;
  auto make = [&](PluginKind kind, auto& out) {
    using T = typename std::decay_t<decltype(out)>::element_type;
    const std::string slot(kind_name(kind));
    out = h.create<T>(slot, c.stages.at(slot).plugin, c.values(slot));
  };
  make(PluginKind::world_model, s.world_model);
  make(PluginKind::codespace, s.codespace);
  make(PluginKind::upsample, s.upsample);
  make(PluginKind::action, s.action);
  if (feedback && c.stages.count(std::string(kind_name(PluginKind::feedback))) != 0) {
    make(PluginKind::feedback, s.feedback);
    if (c.stages.count(std::string(kind_name(PluginKind::replan))) != 0) make(PluginKind::replan, s.replan);
  }
  return s;
}

}  // namespace

EnvCore::EnvCore(const std::string& name, std::optional<std::uint64_t> seed, bool terminate_on_success,
                 const std::map<std::string, std::string>& family_options)
    : name_(name), terminate_on_success_(terminate_on_success), seed_base_(seed ? *seed : random_seed()) {
  {
    std::lock_guard<std::mutex> lock(host_mutex());
    made_ = make_task(name, family_options);
  }
  task_ = made_.task.get();
  obs_dim_ = static_cast<int>(task_->spec().obs_low.size());
}

EnvCore::~EnvCore() {
  planner_.reset();     // the oracle and runner refer to the task
  made_.task.reset();   // the task before its family's library
}

std::uint64_t EnvCore::next_seed() { return lwm::episode_seed(seed_base_, episode_index_++); }

Eigen::VectorXd EnvCore::reset(std::optional<std::uint64_t> seed, std::optional<std::uint64_t> task_seed) {
  if (seed) {
    seed_base_ = *seed;
    episode_index_ = 0;
  }
  episode_seed_ = task_seed ? *task_seed : next_seed();
  Eigen::VectorXd obs = task_->reset(episode_seed_);
  if (obs.size() != obs_dim_)
    throw Error(name_ + ": reset gave " + std::to_string(obs.size()) + " observation values, its spec declares " +
                std::to_string(obs_dim_));
  started_ = true;
  done_ = false;
  elapsed_ = 0;
  actions_.clear();
  initial_ = task_->state();
  if (planner_ && planner_->oracle) planner_->has_plan = planner_->oracle->begin_episode();
  return obs;
}

void EnvCore::check_action(const Eigen::VectorXd& a) const {
  if (a.size() != act_dim())
    throw Error("action has " + std::to_string(a.size()) + " values; " + name_ + " takes " +
                std::to_string(act_dim()) + " (action_space.shape)");
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!std::isfinite(a[i]))
      throw Error("action[" + std::to_string(i) + "] is " + (std::isnan(a[i]) ? "nan" : "infinite") +
                  ": actions must be finite");
}

EnvStep EnvCore::step(const Eigen::VectorXd& a) {
  if (!started_) throw StateError(name_ + ": call reset() before step()");
  if (done_) throw StateError(name_ + ": the episode has ended (terminated or truncated); call reset()");
  check_action(a);
  StepResult r = task_->step(a);
  ++elapsed_;
  actions_.push_back(a);
  if (planner_ && planner_->has_plan) planner_->oracle->stepped(r);
  EnvStep out;
  out.obs = std::move(r.obs);
  out.reward = r.reward;
  out.success = r.success;
  out.physics_fault = r.physics_fault;
  out.terminated = r.terminated || r.physics_fault || (terminate_on_success_ && r.success);
  out.truncated = r.truncated || elapsed_ >= task_->spec().horizon;
  out.info = std::move(r.info);
  done_ = out.terminated || out.truncated;
  return out;
}

void EnvCore::set_planner(const std::string& pipeline, const std::vector<std::string>& stages,
                          const std::vector<std::string>& sets) {
  {
    std::lock_guard<std::mutex> lock(host_mutex());
    pipeline_config(pipeline, stages, sets);  // refuse a bad configuration now
  }
  planner_.reset();
  planner_pipeline_ = pipeline;
  planner_stages_ = stages;
  planner_sets_ = sets;
}

void EnvCore::ensure_planner() {
  if (planner_) return;
  auto p = std::make_unique<Planner>();
  {
    std::lock_guard<std::mutex> lock(host_mutex());
    const PipelineConfig c = pipeline_config(planner_pipeline_, planner_stages_, planner_sets_);
    p->stages = planner_stages(c, planner_pipeline_, true);  // the oracle watches and replans with them
    p->run = c.run_config;
  }
  p->runner = std::make_unique<EpisodeRunner>(*task_, p->stages, p->run);
  p->program = p->runner->prepare();  // resets the task: the episode is restored below
  p->oracle = p->runner->oracle();
  planner_ = std::move(p);
  if (!started_) return;
  // Tasks are deterministic: the same reset seed and actions give the same state, with the
  // oracle following along from the episode's start as if it had been there all the time.
  task_->reset(episode_seed_);
  if (planner_->oracle) planner_->has_plan = planner_->oracle->begin_episode();
  for (const auto& a : actions_) {
    const StepResult r = task_->step(a);
    if (planner_->has_plan) planner_->oracle->stepped(r);
  }
}

Action EnvCore::planner_action() {
  ensure_planner();
  if (!started_) throw StateError(name_ + ": call reset() before planner_action()");
  if (done_) throw StateError(name_ + ": the episode has ended; call reset()");
  if (!planner_->oracle)
    throw PlannerError(name_ + ": the planner has no program: " +
                       (planner_->program.error.empty() ? std::string("none compiled") : planner_->program.error));
  if (!planner_->has_plan)
    throw PlannerError(name_ + ": the program gave no plan for this episode's initial state (seed " +
                       std::to_string(episode_seed_) + ")");
  std::optional<Action> a = planner_->oracle->action();
  if (!a) throw PlannerError(name_ + ": the action planner failed in the current state");
  return *a;
}

PlannerEpisode EnvCore::run_planner(std::optional<std::uint64_t> seed) {
  ensure_planner();
  PlannerEpisode ep;
  Eigen::VectorXd obs = reset(seed);
  ep.episode_seed = episode_seed_;
  if (planner_->has_plan) ep.planned = planner_->oracle->planned();
  const int horizon = task_->spec().horizon;
  const RunConfig& run = planner_->run;
  // The episode runner's rules (engine/src/episode_runner.cpp): how a transition is recorded and
  // when the episode ends.
  for (int t = 0; t < horizon && !done_; ++t) {
    const Action a = planner_action();
    EnvStep r = step(a);
    ep.transitions.push_back({obs, a, r.obs, r.reward,
                              r.terminated || r.physics_fault || (r.success && run.terminate_on_success),
                              r.truncated || t + 1 == horizon, r.success});
    obs = r.obs;
    ep.success = r.success;
    if (r.physics_fault || (r.success && run.terminate_on_success)) break;
  }
  return ep;
}

PlanResult EnvCore::plan(const std::string& pipeline, const std::vector<std::string>& stages,
                         const std::vector<std::string>& sets) {
  if (!started_) throw StateError(name_ + ": call reset() before plan(): it plans from the episode's initial state");
  Stages s;
  {
    std::lock_guard<std::mutex> lock(host_mutex());
    s = planner_stages(pipeline_config(pipeline, stages, sets), pipeline);
  }
  PlanResult out;
  out.world_model_label = s.world_model->label();
  ProgramRequest req;
  req.task = task_->spec();
  req.example = initial_;
  WorldModelReply reply = s.world_model->propose(req);
  if (!reply.ok) throw PlannerError("world model: " + reply.error);
  out.origin = reply.program.origin;
  out.source = reply.program.source;
  CompileResult compiled = s.codespace->compile(reply.program, task_->spec());
  if (!compiled.ok()) throw PlannerError("code space: " + compiled.feedback);
  CallResult call = compiled.fn->call(initial_);
  if (!call.ok) throw PlannerError("the program failed on this initial state: " + call.feedback);
  out.waypoints = std::move(call.waypoints);
  out.substates = upsample_checked(s.upsample, out.waypoints).substates;
  return out;
}

long EnvCore::rollout(const Eigen::MatrixXd& actions) {
  long n = 0;
  for (Eigen::Index i = 0; i < actions.rows(); ++i) {
    if (needs_reset()) reset(std::nullopt);
    step(actions.row(i).transpose());
    ++n;
  }
  return n;
}

}  // namespace lwm::py
