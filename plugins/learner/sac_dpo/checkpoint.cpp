// learner/sac_dpo's checkpoints (learner_loop.hpp): the agent, the buffers and the loop state in
// one torch archive.
#include "learner_loop.hpp"

#include <lwm/atomic_file.hpp>
#include <lwm/error.hpp>

#include <sstream>

namespace fs = std::filesystem;

namespace lwm::sac {

namespace {

constexpr const char* kCheckpointFormat = "lwm-sac-dpo-checkpoint-5";  // 5: sealed (lwm/atomic_file.hpp)

torch::Tensor rows(const std::vector<Eigen::VectorXd>& v, long width) {
  torch::Tensor t = torch::zeros({static_cast<long>(v.size()), width}, torch::kFloat64);
  double* p = t.data_ptr<double>();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (long k = 0; k < width; ++k) p[i * width + k] = v[i][k];
  return t;
}

Eigen::VectorXd row(const torch::Tensor& t, long i) {
  const long w = t.size(1);
  Eigen::VectorXd v(w);
  const double* p = t.data_ptr<double>() + i * w;
  for (long k = 0; k < w; ++k) v[k] = p[k];
  return v;
}

}  // namespace

void save_checkpoint(const fs::path& file, const std::string& fp, Agent& agent, const ReplayBuffer& d,
                     const ReplayBuffer& dp, const ReplayBuffer& labelled, const LoopState& st, int act_dim) {
  torch::serialize::OutputArchive ar;
  ar.write("format", c10::IValue(std::string(kCheckpointFormat)));
  ar.write("fingerprint", c10::IValue(fp));
  torch::serialize::OutputArchive a, b, c, e;
  agent.save(a);
  d.save(b);
  dp.save(c);
  labelled.save(e);
  ar.write("agent", a);
  ar.write("replay", b);
  ar.write("planned", c);
  ar.write("labelled", e);
  auto integer = [&](const char* k, long v) { ar.write(k, c10::IValue(static_cast<int64_t>(v))); };
  auto real = [&](const char* k, double v) { ar.write(k, c10::IValue(v)); };
  integer("step", st.step);
  integer("updates", st.updates);
  real("credit", st.credit);
  integer("episode", st.episode);
  integer("in_episode", st.in_episode);
  integer("ep_success", st.ep_success);
  real("ep_return", st.ep_return);
  integer("ep_length", st.ep_length);
  integer("episodes_done", st.episodes_done);
  integer("train_successes", st.train_successes);
  integer("replay_mismatches", st.replay_mismatches);
  real("bc_nll", st.bc_nll);
  real("distil_kl", st.distil_kl);
  integer("expert_selected", st.expert_selected);
  real("expert_select_success", st.expert_select_success);
  real("target_entropy", st.target_entropy);
  real("warmup_loss", st.warmup_loss);
  integer("warmup_updates", st.warmup_updates);
  real("expert_nll", st.expert_nll);
  integer("oracle_plans", st.oracle_plans);
  integer("noisy_demo_steps", st.noisy_demo_steps);
  integer("noisy_labels", st.noisy_labels);
  integer("noisy_episodes", st.noisy_episodes);
  integer("noisy_failed", st.noisy_failed);
  integer("clean_demos", st.clean_demos);
  real("noisy_final_std", st.noisy_final_std);
  integer("selected", st.selected);
  real("select_policy", st.select[policy_mean]);
  real("select_expert", st.select[expert_mean]);
  real("select_policy_sample", st.select[policy_sample]);
  real("select_expert_sample", st.select[expert_sample]);
  ar.write("actions", rows(st.actions, act_dim), true);
  ar.write("obs", rows({st.obs}, st.obs.size()), true);
  const UpdateStats& u = st.last;
  ar.write("last", torch::tensor({u.critic_loss, u.actor_loss, u.alpha, u.entropy, u.q, u.reg, u.reg_active},
                                 torch::kFloat64),
           true);
  std::vector<Eigen::VectorXd> curve;
  for (const auto& p : st.curve)
    curve.push_back(Eigen::Vector4d(static_cast<double>(p.env_steps), p.success_rate, p.mean_return, p.mean_length));
  ar.write("curve", rows(curve, 4), true);
  std::ostringstream bytes;
  ar.save_to(bytes);
  // lwm/atomic_file.hpp: a kill mid-write or a full disk leaves the previous checkpoint intact,
  // and the seal's digest catches damage that torch's reader would load silently.
  write_file_atomically(file, seal(bytes.str(), kCheckpointFormat));
}

namespace {

void read_checkpoint(const fs::path& file, std::istream& bytes, const std::string& fp, Agent& agent, ReplayBuffer& d,
                     ReplayBuffer& dp, ReplayBuffer& labelled, LoopState& st) {
  torch::serialize::InputArchive ar;
  ar.load_from(bytes);
  c10::IValue v;
  ar.read("format", v);
  if (v.toStringRef() != kCheckpointFormat) throw Error(file.string() + " is not a learner/sac_dpo checkpoint");
  ar.read("fingerprint", v);
  if (v.toStringRef() != fp)
    throw Error("the checkpoint " + file.string() + " was written under another configuration; it has\n  " +
                v.toStringRef() + "\nthis run has\n  " + fp);
  torch::serialize::InputArchive a, b, c, e;
  ar.read("agent", a);
  ar.read("replay", b);
  ar.read("planned", c);
  ar.read("labelled", e);
  agent.load(a);
  d.load(b);
  dp.load(c);
  labelled.load(e);
  auto integer = [&](const char* k) {
    ar.read(k, v);
    return static_cast<long>(v.toInt());
  };
  auto real = [&](const char* k) {
    ar.read(k, v);
    return v.toDouble();
  };
  st.step = integer("step");
  st.updates = integer("updates");
  st.credit = real("credit");
  st.episode = integer("episode");
  st.in_episode = integer("in_episode") != 0;
  st.ep_success = integer("ep_success") != 0;
  st.ep_return = real("ep_return");
  st.ep_length = integer("ep_length");
  st.episodes_done = integer("episodes_done");
  st.train_successes = integer("train_successes");
  st.replay_mismatches = integer("replay_mismatches");
  st.bc_nll = real("bc_nll");
  st.distil_kl = real("distil_kl");
  st.expert_selected = static_cast<int>(integer("expert_selected"));
  st.expert_select_success = real("expert_select_success");
  st.target_entropy = real("target_entropy");
  st.warmup_loss = real("warmup_loss");
  st.warmup_updates = integer("warmup_updates");
  st.expert_nll = real("expert_nll");
  st.oracle_plans = integer("oracle_plans");
  st.noisy_demo_steps = integer("noisy_demo_steps");
  st.noisy_labels = integer("noisy_labels");
  st.noisy_episodes = integer("noisy_episodes");
  st.noisy_failed = integer("noisy_failed");
  st.clean_demos = integer("clean_demos");
  st.noisy_final_std = real("noisy_final_std");
  st.selected = static_cast<int>(integer("selected"));
  st.select[policy_mean] = real("select_policy");
  st.select[expert_mean] = real("select_expert");
  st.select[policy_sample] = real("select_policy_sample");
  st.select[expert_sample] = real("select_expert_sample");
  torch::Tensor t;
  ar.read("actions", t, true);
  st.actions.clear();
  for (long i = 0; i < t.size(0); ++i) st.actions.push_back(row(t, i));
  ar.read("obs", t, true);
  st.obs = row(t, 0);
  ar.read("last", t, true);
  const double* l = t.data_ptr<double>();
  st.last = {l[0], l[1], l[2], l[3], l[4], l[5], l[6]};
  ar.read("curve", t, true);
  st.curve.clear();
  for (long i = 0; i < t.size(0); ++i) {
    const Eigen::VectorXd r = row(t, i);
    st.curve.push_back({static_cast<long>(r[0]), r[1], r[2], r[3]});
  }
}

}  // namespace

void load_checkpoint(const fs::path& file, const std::string& fp, Agent& agent, ReplayBuffer& d, ReplayBuffer& dp,
                     ReplayBuffer& labelled, LoopState& st) {
  auto refuse = [&](const std::string& why) {
    return Error("cannot resume from " + file.string() + ": the checkpoint is truncated or corrupted (" +
                 why.substr(0, why.find('\n')) + "); delete it to start the learner from the beginning");
  };
  std::istringstream bytes;
  try {
    bytes.str(unseal(file, kCheckpointFormat));  // a checkpoint cut short or damaged stops here
  } catch (const Error& e) {
    throw refuse(e.what());
  }
  try {
    read_checkpoint(file, bytes, fp, agent, d, dp, labelled, st);
  } catch (const Error&) {
    throw;  // the learner's own refusal (another configuration, other sizes) says what is wrong
  } catch (const std::exception& e) {  // torch's reader
    throw refuse(e.what());
  }
}

}  // namespace lwm::sac
