// The exported policy of learner/sac_dpo (sac_core.hpp): a plain dict that Python's torch.load
// reads (docs/learning-reference.md, "The exported policy (Python)").
#include "sac_core.hpp"

#include <lwm/atomic_file.hpp>
#include <lwm/error.hpp>

#include <fstream>
#include <iterator>

namespace lwm::sac {

void export_actor(GaussianActorImpl& actor, const AgentConfig& c, const Eigen::VectorXd& low,
                  const Eigen::VectorXd& high, const std::filesystem::path& file, Agent* ibrl_agent,
                  const std::vector<int>& held, const Eigen::VectorXd& held_value, bool sample,
                  const std::vector<GaussianActor>& ensemble) {
  const auto parameters = [](torch::nn::Module& m) {
    c10::Dict<std::string, torch::Tensor> out;
    for (const auto& p : m.named_parameters()) out.insert(p.key(), p.value().detach().clone());
    return out;
  };
  const auto members = [&](const std::vector<GaussianActor>& nets) {
    c10::impl::GenericList out(c10::AnyType::get());
    for (const auto& m : nets) out.push_back(parameters(*m.ptr()));
    return out;
  };
  c10::impl::GenericDict d(c10::StringType::get(), c10::AnyType::get());
  d.insert("format", std::string("lwm-actor-2"));
  d.insert("obs_dim", static_cast<int64_t>(c.obs_dim));
  d.insert("act_dim", static_cast<int64_t>(c.act_dim));
  d.insert("hidden", static_cast<int64_t>(c.hidden));
  d.insert("layers", static_cast<int64_t>(c.layers));
  d.insert("log_std_min", actor.log_std_min);
  d.insert("log_std_max", actor.log_std_max);
  d.insert("action_low", torch::from_blob(const_cast<double*>(low.data()), {low.size()}, torch::kFloat64).clone());
  d.insert("action_high", torch::from_blob(const_cast<double*>(high.data()), {high.size()}, torch::kFloat64).clone());
  d.insert("state_dict", parameters(actor));
  if (actor.act_dim != c.act_dim) d.insert("chunk", static_cast<int64_t>(actor.act_dim / c.act_dim));  // a chunked expert
  if (!ensemble.empty()) d.insert("ensemble", members(ensemble));
  d.insert("obs_mean", actor.obs_mean.detach().clone());
  d.insert("obs_scale", actor.obs_scale.detach().clone());
  d.insert("prev_action_input", c.prev_action_input);
  d.insert("time_input", c.time_input);
  d.insert("horizon", static_cast<int64_t>(c.horizon));
  std::vector<int64_t> channels(held.begin(), held.end());
  std::vector<double> values;
  for (int k : held) values.push_back(held_value[k]);
  d.insert("held_channels", torch::tensor(channels, torch::kInt64));
  d.insert("held_values", torch::tensor(values, torch::kFloat64));
  if (sample) d.insert("sample", true);
  if (ibrl_agent != nullptr) {
    d.insert("select", std::string("ibrl"));
    d.insert("expert_state_dict", parameters(*ibrl_agent->expert));
    if (ibrl_agent->config().expert_chunk > 1)
      d.insert("expert_chunk", static_cast<int64_t>(ibrl_agent->config().expert_chunk));
    if (!ibrl_agent->expert_more.empty()) d.insert("expert_ensemble", members(ibrl_agent->expert_more));
    d.insert("expert_log_std_min", ibrl_agent->expert->log_std_min);
    d.insert("critic_state_dict", parameters(*ibrl_agent->critic));
    d.insert("critic_layer_norm", ibrl_agent->config().critic_norm);
  }
  const std::vector<char> bytes = torch::pickle_save(c10::IValue(d));
  write_file_atomically(file, std::string_view(bytes.data(), bytes.size()));  // lwm/atomic_file.hpp
}

GaussianActor import_actor(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot read " + file.string());
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const c10::IValue v = torch::pickle_load(bytes);
  const auto d = v.toGenericDict();
  if (d.at("format").toStringRef() != "lwm-actor-2") throw Error(file.string() + " is not an lwm actor (lwm-actor-2)");
  const int64_t chunk = d.contains("chunk") ? d.at("chunk").toInt() : 1;  // a chunked expert's net
  GaussianActor actor(static_cast<int>(d.at("obs_dim").toInt()), static_cast<int>(d.at("act_dim").toInt() * chunk),
                      static_cast<int>(d.at("hidden").toInt()), static_cast<int>(d.at("layers").toInt()),
                      d.at("log_std_min").toDouble(), d.at("log_std_max").toDouble());
  const auto state = d.at("state_dict").toGenericDict();
  torch::NoGradGuard no_grad;
  for (auto& p : actor->named_parameters()) p.value().copy_(state.at(p.key()).toTensor());
  actor->obs_mean.copy_(d.at("obs_mean").toTensor());
  actor->obs_scale.copy_(d.at("obs_scale").toTensor());
  return actor;
}

}  // namespace lwm::sac
