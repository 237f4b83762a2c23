#pragma once
// The numerical core of learner/sac_dpo on libtorch: distribution maths of tanh-squashed diagonal
// Gaussians, the actor and twin-critic networks, the replay buffers, and one agent that runs
// behaviour cloning (the expert π^E, paper eq. 3), SAC updates and the distillation term
// γ·KL(π‖π^E) (paper eq. 4-5). Everything random draws from the agent's own torch generator, so a
// run is a function of its seed and can be checkpointed and resumed bit for bit.
//
// Conventions: actions here are the task's action box mapped affinely onto [-1, 1] ("normalised");
// a = tanh(u) with u the pre-tanh Gaussian sample, kept from sampling (never recomputed by atanh).
// Log-densities are with respect to the normalised action.
#include <lwm/stage.hpp>

#include <torch/torch.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace lwm::sac {

/// Threads of torch's intra-op pool and of OpenBLAS (process-wide).
void set_threads(int n);
/// Keeps freed memory in the process (glibc's mmap and trim thresholds, process-wide): libtorch
/// frees every activation back to glibc, which unmapped them, and each update faulted the same
/// pages in again (docs/notes/learning-log-1.md, "Throughput"). Numerics are unaffected.
void keep_freed_memory();

// ---- distribution maths; every function sums over the last dimension ----

/// log(1 − tanh²u) in the stable form 2·(log 2 − u − softplus(−2u)): exact for any u (no ε).
torch::Tensor log1m_tanh_sq(const torch::Tensor& u);
/// log N(u; μ, σ²) of a diagonal Gaussian, σ = exp(log_std).
torch::Tensor gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mu, const torch::Tensor& log_std);
/// log-density of a = tanh(u) when u ~ N(μ, σ²): change of variables, log N(u) − log(1 − tanh²u).
torch::Tensor squashed_log_prob(const torch::Tensor& u, const torch::Tensor& mu, const torch::Tensor& log_std);
/// KL(p ‖ q) of two diagonal Gaussians in closed form. Because tanh is a bijection shared by the
/// actor and the expert, this is also the KL of the squashed policies.
torch::Tensor gaussian_kl(const torch::Tensor& mu_p, const torch::Tensor& log_std_p,
                          const torch::Tensor& mu_q, const torch::Tensor& log_std_q);
/// atanh(clamp(y, −clip, clip)): pre-tanh targets for demonstration actions (clip < 1).
torch::Tensor atanh_clipped(const torch::Tensor& y, double clip);
/// r + γ·(1 − no_bootstrap)·next_value. Truncation by the horizon bootstraps (no_bootstrap = 0).
torch::Tensor td_target(const torch::Tensor& reward, const torch::Tensor& no_bootstrap,
                        const torch::Tensor& next_value, double gamma);
/// The entropy-coefficient loss on log α: −log α · (log π + target_entropy), log π detached.
/// Its gradient is negative (α rises) when the entropy −log π is below the target.
torch::Tensor alpha_loss(const torch::Tensor& log_alpha, const torch::Tensor& log_prob, double target_entropy);
/// target ← (1 − τ)·target + τ·source, parameter by parameter (the modules share a layout).
void polyak_update(torch::nn::Module& target, const torch::nn::Module& source, double tau);
/// The same on two flat parameter tensors (flatten_parameters) of one layout: two ops in all.
void polyak_update(torch::Tensor& target, const torch::Tensor& source, double tau);

/// Makes every tensor of `params` a view of one new contiguous float32 tensor (their values kept)
/// and returns it, so that element-wise work over all of them is one op. Module::load replaces a
/// parameter's storage; flatten again after it.
torch::Tensor flatten_parameters(const std::vector<torch::Tensor>& params);

/// Adam with PyTorch's defaults (β 0.9 and 0.999, ε 1e-8, no weight decay) and the arithmetic of
/// torch::optim::Adam, run over flattened parameters: their gradients are views of one buffer
/// too, so a step is 8 ops whatever the number of parameter tensors (torch::optim::Adam runs 8
/// per tensor, plus 2 per tensor to zero the gradients).
class FlatAdam {
 public:
  FlatAdam(std::vector<torch::Tensor> params, double lr);
  void zero_grad();
  void step();
  /// Flattens the parameters again (after Module::load replaced their storage).
  void flatten();
  const torch::Tensor& flat() const { return value_; }
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

 private:
  std::vector<torch::Tensor> params_;
  torch::Tensor value_, grad_, exp_avg_, exp_avg_sq_;
  double lr_;
  std::int64_t steps_ = 0;
};

/// Whether the TD target of a recorded transition bootstraps from its next observation: a
/// horizon cut does; a task termination or a physics fault does not; an episode ended by the
/// success rule does unless `success_is_terminal` (the Meta-World MDP goes on after success; the
/// runner only stops early to save steps).
bool bootstraps(const Transition& t, bool success_is_terminal);

// ---- networks ----

/// An MLP in → hidden (× layers, ReLU) → out, registered as a Sequential; with `layer_norm` each
/// hidden Linear is followed by a LayerNorm (with its affine scale and shift) before the ReLU.
torch::nn::Sequential make_mlp(int in, int out, int hidden, int layers, bool layer_norm = false);
/// Re-initialises every Linear of `net` from `gen` (PyTorch's default uniform ±1/√fan_in for
/// weights and biases), so initial weights depend on the run seed only.
void init_mlp(torch::nn::Sequential& net, at::Generator& gen);

/// obs → (μ, log σ) of the pre-tanh Gaussian; log σ is squashed smoothly into [min, max].
struct GaussianActorImpl : torch::nn::Module {
  GaussianActorImpl(int obs_dim, int act_dim, int hidden, int layers, double log_std_min, double log_std_max);
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& obs);
  torch::nn::Sequential net{nullptr};
  torch::Tensor obs_mean, obs_scale;  ///< buffers: the net sees (obs − obs_mean) · obs_scale
  int act_dim;
  double log_std_min, log_std_max;
};
TORCH_MODULE(GaussianActor);

/// Two independent Q networks on concat(obs, action), with LayerNorm hidden layers when
/// `layer_norm`.
struct TwinCriticImpl : torch::nn::Module {
  TwinCriticImpl(int obs_dim, int act_dim, int hidden, int layers, bool layer_norm = false);
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& obs, const torch::Tensor& act);
  torch::Tensor min_q(const torch::Tensor& obs, const torch::Tensor& act);
  torch::nn::Sequential q1{nullptr}, q2{nullptr};
  torch::Tensor obs_mean, obs_scale;  ///< buffers: the nets see (obs − obs_mean) · obs_scale
};
TORCH_MODULE(TwinCritic);

struct PolicySample {
  torch::Tensor mu, log_std;  ///< the pre-tanh Gaussian
  torch::Tensor u;            ///< the reparameterised pre-tanh sample
  torch::Tensor action;       ///< tanh(u), normalised
  torch::Tensor log_prob;     ///< exact log-density of `action`, shape [B]
};
/// Reparameterised sample u = μ + σ·ε, ε from `gen`.
PolicySample sample_policy(GaussianActor& actor, const torch::Tensor& obs, at::Generator& gen);
/// The same from a given pre-tanh Gaussian.
PolicySample sample_gaussian(const torch::Tensor& mu, const torch::Tensor& log_std, at::Generator& gen);
/// One diagonal Gaussian for an ensemble's members (μ_k, log σ_k), by moment matching: μ = mean
/// of the μ_k, σ² = mean of (σ_k² + μ_k²) − μ², so σ grows where the members disagree; log σ is
/// clamped to at most `log_std_max`. One member is returned as it is.
std::pair<torch::Tensor, torch::Tensor> ensemble_gaussian(const std::vector<std::pair<torch::Tensor, torch::Tensor>>& members,
                                                          double log_std_max);

// ---- replay buffers ----

struct Batch {
  torch::Tensor obs, act, reward, next_obs, no_bootstrap;  ///< float32; act normalised
  long size() const { return obs.defined() ? obs.size(0) : 0; }
};

/// The rows of `a` followed by those of `b`.
Batch concat(const Batch& a, const Batch& b);

/// A ring buffer of transitions in preallocated float32 tensors.
class ReplayBuffer {
 public:
  ReplayBuffer(int obs_dim, int act_dim, long capacity);
  /// `act` is normalised to [-1, 1] (clipped here, as the task clips).
  void add(const Eigen::VectorXd& obs, const Eigen::VectorXd& act, double reward,
           const Eigen::VectorXd& next_obs, bool no_bootstrap);
  long size() const { return size_; }
  long capacity() const { return capacity_; }
  /// `n` transitions drawn uniformly with replacement.
  Batch sample(long n, at::Generator& gen) const;
  /// The rows `index` (int64) of the stored transitions.
  Batch gather(const torch::Tensor& index) const;
  Batch all() const;
  void save(torch::serialize::OutputArchive& archive) const;
  void load(torch::serialize::InputArchive& archive);

 private:
  int obs_dim_, act_dim_;
  long capacity_, size_ = 0, next_ = 0;
  torch::Tensor obs_, act_, reward_, next_obs_, no_bootstrap_;
};

/// RLPD's symmetric sampling: round(demo_ratio·n) rows drawn from `demos`, then the rest from
/// `replay` (all n from `replay` when `demos` is empty or the share rounds to 0).
Batch mixed_sample(const ReplayBuffer& replay, const ReplayBuffer& demos, long n, double demo_ratio, at::Generator& gen);

// ---- action chunks (expert_chunk) ----

/// The BC targets of an expert that predicts `chunk` actions: row n's are the actions of rows n,
/// n+1, ..., n+chunk−1 of the same episode, laid out step after step ([N, chunk·A]); a step past
/// the episode's end is 0 and masked out ([N, chunk], 1 where the step exists). `act` holds the
/// episodes' rows one episode after the other, `episode_lengths` their lengths (summing to N).
struct ChunkTargets {
  torch::Tensor act, mask;
};
ChunkTargets chunk_targets(const torch::Tensor& act, const std::vector<long>& episode_lengths, int chunk);

/// ACT's temporal ensemble within one episode: every step adds the chunk the expert predicts
/// there, and the step's action is the mean of what the predictions of the last `chunk` steps say
/// for it, oldest first. A step that made no prediction (random actions) leaves a gap.
class ChunkMemory {
 public:
  explicit ChunkMemory(int chunk = 1) : chunk_(chunk) {}
  /// Adds `prediction` ([chunk, A] normalised actions, made at episode step `t`) and returns the
  /// action for step t ([A]): the mean over the predictions made at t−chunk+1, ..., t.
  torch::Tensor next(long t, const torch::Tensor& prediction);
  void clear() { made_.clear(); }
  int chunk() const { return chunk_; }

 private:
  int chunk_;
  std::deque<std::pair<long, torch::Tensor>> made_;
};

// ---- the agent ----

enum class Method { Sac, Dpo, Bc };
Method parse_method(const std::string& name);  ///< "sac" | "dpo" | "bc"; throws lwm::Error
std::string method_name(Method m);

struct AgentConfig {
  int obs_dim = 0, act_dim = 0;
  int hidden = 256, layers = 2;
  double lr = 3e-4, gamma = 0.99, tau = 0.005;
  double alpha_init = 1.0;
  double alpha_max = 0.0;       ///< > 0: the tuned α never exceeds it
  double target_entropy = 0.0;  ///< usually −act_dim
  double log_std_min = -5.0, log_std_max = 2.0;
  /// Floor of the expert's log σ. BC on near-deterministic demonstrations drives σ_E to its floor;
  /// the KL then pulls π's σ there too, which must not fight the entropy target (docs/notes/learning-log-1.md).
  double expert_log_std_min = -2.0;
  /// Whose entropy the entropy terms (TD target, actor loss, α loss, the `expert` target) measure:
  /// false, the squashed policy's (standard SAC); true, the pre-tanh Gaussian's, which does not
  /// fall without bound as the actor saturates its actions (docs/notes/learning-log-2.md).
  bool gaussian_entropy = false;
  /// dpo: the α loss aims each sample's entropy at the expert's entropy at the same state (the σ
  /// that the KL asks for there) instead of the fixed target_entropy.
  bool expert_batch_target = false;
  /// The TD target includes the entropy bonus −α log π(a'|s') (soft values, standard SAC). Without
  /// it the critic learns the plain Q of the policy, on the reward's scale whatever α is.
  bool backup_entropy = true;
  /// LayerNorm in the critics' hidden layers (RLPD, IBRL).
  bool critic_norm = false;
  /// Networks of the BC expert (an ensemble when > 1): π^E is their ensemble_gaussian.
  int expert_members = 1;
  /// Actions each expert network predicts (expert_chunk): its output is chunk·A means and log σ;
  /// the first A are π^E, and acting it is the ChunkMemory of its predictions.
  int expert_chunk = 1;
  /// BC of the expert fits its mean action tanh(μ) by squared error to the demonstrations'
  /// actions and its σ alone by likelihood (μ held), instead of both by likelihood (bc_loss).
  bool bc_squared_error = false;
  /// IBRL's rule (dpo, bc): the agent acts with, and bootstraps from, whichever of the expert's
  /// mean action tanh(μ_E) and the actor's action the critic values higher (docs/learning.md).
  bool ibrl = false;
  /// The last act_dim inputs are the previous action (the learner builds them; the export records it).
  bool prev_action_input = false;
  /// The last input is the episode's elapsed steps / horizon (the export records it and the horizon).
  bool time_input = false;
  int horizon = 0;
  Method method = Method::Dpo;
  std::uint64_t seed = 0;
};

/// What one update measured (means over the batch).
struct UpdateStats {
  double critic_loss = 0, actor_loss = 0, alpha = 0, entropy = 0, q = 0;
  double reg = 0;          ///< the KL (dpo) or the BC loss (bc) before weighting
  double reg_active = 0;   ///< fraction of samples the gate let through (1 without a gate)
};

class Agent {
 public:
  explicit Agent(const AgentConfig& config);
  const AgentConfig& config() const { return config_; }

  /// Behaviour cloning of the expert by maximum likelihood of the pre-tanh targets atanh(clip(a))
  /// (the tanh Jacobian term is constant in the parameters), Adam at the agent's lr, minibatches
  /// of `batch` drawn as shuffled epochs, each step followed by a decoupled weight decay
  /// θ ← θ (1 − lr · weight_decay) (AdamW's). Each member of an ensemble is fitted so, one after
  /// the other, with its own initialisation, optimiser and epochs' order. Returns the mean
  /// negative log-likelihood of the last epoch (over the members). A chunked expert
  /// (expert_chunk > 1) is fitted to `chunks` (chunk_targets of demos' rows), the mean NLL over
  /// the steps that exist. With bc_squared_error the mean's loss is the squared error of tanh(μ),
  /// and the NLL (still returned) trains σ alone.
  double train_expert(const Batch& demos, int epochs, int batch, double action_clip, double weight_decay = 0.0,
                      const ChunkTargets* chunks = nullptr);
  /// One BC step of the expert on `labelled` (the same loss and optimiser as train_expert), for
  /// an expert that keeps learning from the planner's labels (dagger). Returns the batch's NLL.
  double expert_step(const Batch& labelled, double action_clip);
  /// The actor starts as the expert. One network: a copy, the same μ, its log σ mapping the same
  /// raw output through the actor's own bounds (of a chunked expert: its first action). An
  /// ensemble: the actor is fitted to π^E by
  /// minimising KL(π^E ‖ π) at the states of `demos`, `epochs` shuffled epochs of `batch`, and its
  /// optimiser then starts afresh. Returns the last epoch's mean KL (0 for a copy).
  double actor_from_expert(const Batch& demos, int epochs, int batch);
  /// An ensemble becomes one network: the first member is fitted to π^E (the ensemble's
  /// Gaussian) by minimising KL(π^E ‖ π_1) at the states of `demos`, as actor_from_expert fits
  /// the actor, and the other members are dropped, so that π^E costs one network from then on.
  /// Returns the last epoch's mean KL (0, and nothing changes, for one network).
  double distil_expert(const Batch& demos, int epochs, int batch);
  /// The expert's networks: 1 + expert_more.size().
  int expert_count() const { return 1 + static_cast<int>(expert_more.size()); }
  /// Runs `f` with member k (0: `expert`) acting alone as π^E; the ensemble is as before after.
  void with_expert_member(int k, const std::function<void()>& f);
  /// Member k becomes the whole expert (in the `expert` slot, with its optimiser); the others
  /// are dropped, so that π^E costs one network from then on.
  void keep_expert_member(int k);
  /// Every network (actor, expert, critics) standardises its observations by the mean and
  /// standard deviation (at least `std_floor`, one per column) of the rows of `obs`, from then on.
  void set_obs_normaliser(const torch::Tensor& obs, const torch::Tensor& std_floor);

  /// One critic step on `batch` (TD targets from the target critic and the current actor).
  double critic_step(const Batch& batch);
  /// The soft TD targets of `batch`: r + γ(1 − no_bootstrap)(min Q_targ(s', a') − α log π(a'|s')).
  torch::Tensor td_targets(const Batch& batch);
  /// One full SAC update: critic, actor (+ reg_weight × the method's regulariser, gated per
  /// sample when `gated`), entropy coefficient, Polyak averaging of the target critic.
  /// `demos` is a batch from D_p (used by method bc).
  UpdateStats update(const Batch& batch, const Batch* demos, double reg_weight, bool gated);

  /// Normalised action for one observation: tanh(μ) when deterministic, else a sample drawn
  /// from `draws` (null: the agent's own generator); with `ibrl`, that action or the expert's
  /// tanh(μ_E), whichever the critic values higher. A chunked expert's action is its episode's
  /// `memory` after adding what it predicts at episode step `t` (ChunkMemory::next); without a
  /// memory, its first action.
  Eigen::VectorXd act(const Eigen::VectorXd& obs, bool deterministic, at::Generator* draws = nullptr,
                      ChunkMemory* memory = nullptr, long t = 0);
  /// What act() adds to `memory` at step t in a training episode (IBRL's expert proposal, the
  /// mean chunk): to rebuild the memory of an episode replayed on resuming.
  void remember_expert(const Eigen::VectorXd& obs, long t, ChunkMemory& memory);
  /// From now on act() is the expert's: tanh(μ_E) when deterministic, else a sample of π^E.
  void act_as_expert(bool on) { expert_acts_ = on; }
  bool acts_as_expert() const { return expert_acts_; }
  double alpha() const;
  /// π^E's pre-tanh Gaussian at `obs`: the expert network's, or the ensemble's (ensemble_gaussian);
  /// a chunked expert's first action.
  std::pair<torch::Tensor, torch::Tensor> expert_pi(const torch::Tensor& obs);
  /// The same over the whole chunk ([B, chunk·A]); expert_pi for one action.
  std::pair<torch::Tensor, torch::Tensor> expert_chunk_pi(const torch::Tensor& obs);
  /// Mean entropy −E[log π_E(a|s)] of the expert over `obs`, from `samples` draws per state.
  double expert_entropy(const torch::Tensor& obs, int samples);
  void set_target_entropy(double h) { config_.target_entropy = h; }

  void save(torch::serialize::OutputArchive& archive);
  void load(torch::serialize::InputArchive& archive);

  GaussianActor actor{nullptr}, expert{nullptr};
  /// The ensemble's members after `expert` (AgentConfig::expert_members − 1 of them).
  std::vector<GaussianActor> expert_more;
  TwinCritic critic{nullptr}, critic_target{nullptr};
  torch::Tensor log_alpha;
  at::Generator gen;

 private:
  /// log π of a sample as the entropy terms measure it (AgentConfig::gaussian_entropy).
  torch::Tensor entropy_log_prob(const PolicySample& pi) const;
  /// `net` fitted to π^E by KL(π^E ‖ net) on `demos`' states (targets taken before the first step).
  double fit_to_expert(GaussianActorImpl& net, FlatAdam& opt, const Batch& demos, int epochs, int batch);
  /// fit_member: one network's maximum-likelihood BC (train_expert's loop) on pre-tanh targets.
  double fit_member(GaussianActorImpl& net, FlatAdam& opt, const torch::Tensor& obs, const torch::Tensor& target_u,
                    int epochs, int batch, double weight_decay, const torch::Tensor& mask);
  /// A normalised action of the expert's chunk output ([1, chunk·A]): itself for one action, else
  /// memory's next(t) or, without a memory, its first action.
  torch::Tensor chunk_action(const torch::Tensor& a, ChunkMemory* memory, long t) const;
  /// IBRL's expert proposal at `x` ([1, obs]): the expert's mean action through chunk_action.
  torch::Tensor expert_proposal(const torch::Tensor& x, ChunkMemory* memory, long t);
  torch::Tensor regulariser(const Batch& batch, const Batch* demos, const PolicySample& pi,
                            const std::pair<torch::Tensor, torch::Tensor>& pi_e, bool gated, double& active);
  AgentConfig config_;
  bool expert_acts_ = false;
  std::unique_ptr<FlatAdam> actor_opt_, critic_opt_, alpha_opt_, expert_opt_;
  std::vector<std::unique_ptr<FlatAdam>> expert_more_opts_;
  torch::Tensor critic_target_flat_;
};

/// IBRL's choice, row by row: where q_b > q_a the row of b, else the row of a ([B, A] actions,
/// [B] values). Ties keep a.
torch::Tensor select_higher(const torch::Tensor& a, const torch::Tensor& q_a, const torch::Tensor& b,
                            const torch::Tensor& q_b);

/// Converts Eigen observations/actions to a float32 row tensor.
torch::Tensor to_tensor(const Eigen::VectorXd& v);

/// The actor as a plain dict for Python: {"format": "lwm-actor-2", "obs_dim", "act_dim", "hidden",
/// "layers", "log_std_min", "log_std_max", "action_low", "action_high", "obs_mean", "obs_scale",
/// "state_dict": {name: tensor}, "prev_action_input": bool, "time_input": bool, "horizon": int}
/// (the net's input is (x − obs_mean) · obs_scale, with x the observation, followed by the
/// previous normalised action when prev_action_input, then by the steps taken / horizon when
/// time_input),
/// written with torch::pickle_save (Python: torch.load(path)). With `ibrl_agent` (an agent with
/// AgentConfig::ibrl) the dict also holds "select": "ibrl", "expert_state_dict",
/// "expert_log_std_min", "critic_state_dict" and "critic_layer_norm": the policy is then the
/// higher-Q of tanh(μ) and tanh(μ_E) under min(Q1, Q2) (docs/learning.md); an ensemble expert adds
/// "expert_ensemble", the state dicts of its further members. `ensemble` (when the exported policy
/// is itself an ensemble expert) adds "ensemble", likewise: the policy's Gaussian is then the
/// ensemble_gaussian of "state_dict" and those. "held_channels" and
/// "held_values" (int64 and float64 tensors, maybe empty) list the normalised action channels the
/// policy does not choose and their values (hold_unused_channels). With `sample` (act_mode) the
/// dict holds "sample": true: the policy draws tanh(μ + σ·ε), σ = exp(log σ) from the net's second
/// half squashed into [log_std_min, log_std_max], instead of taking tanh(μ). A chunked expert
/// (expert_chunk) says so with "chunk" (the policy is that expert) or "expert_chunk" (IBRL's
/// expert): its net gives chunk·A means and then chunk·A raw log σ, and the action is its
/// ChunkMemory's over the episode (the first A alone for one stateless input).
void export_actor(GaussianActorImpl& actor, const AgentConfig& config, const Eigen::VectorXd& action_low,
                  const Eigen::VectorXd& action_high, const std::filesystem::path& file,
                  Agent* ibrl_agent = nullptr, const std::vector<int>& held = {},
                  const Eigen::VectorXd& held_value = {}, bool sample = false,
                  const std::vector<GaussianActor>& ensemble = {});
/// Reads an exported actor back (torch::pickle_load) into a new module (a chunked expert's
/// whole net, with chunk·A outputs).
GaussianActor import_actor(const std::filesystem::path& file);

}  // namespace lwm::sac
