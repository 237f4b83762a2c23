// lwm_policy_probe POLICY.pt INPUTS: the C++ actor's actions for tests/python/test_policy.py.
// Loads an exported policy (plugins/learner/sac_dpo/actor_export.cpp) into the learner's own
// Agent and prints, for every row of INPUTS (the network's inputs: observation [, previous
// normalised action] [, steps / horizon], whitespace-separated), the action Agent::act gives
// deterministically (an exported ensemble, "ensemble", acts as the agent's ensemble expert does;
// "expert_ensemble" completes IBRL's expert; a chunked expert, "chunk" or "expert_chunk", gives its
// first action, as Agent::act does without an episode's memory), its held channels set and mapped into the action box as the learner's
// sac::Env does (plugins/learner/sac_dpo/sac_env.hpp), one row per line at full precision.
#include "sac_core.hpp"

#include <lwm/error.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

namespace {

using namespace lwm::sac;

void copy_parameters(torch::nn::Module& m, const c10::impl::GenericDict& state) {
  torch::NoGradGuard no_grad;
  for (auto& p : m.named_parameters()) p.value().copy_(state.at(p.key()).toTensor());
}

Eigen::VectorXd vec(const torch::Tensor& t) {
  const torch::Tensor d = t.to(torch::kFloat64).contiguous();
  return Eigen::Map<const Eigen::VectorXd>(d.data_ptr<double>(), d.numel());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: lwm_policy_probe POLICY.pt INPUTS\n");
    return 2;
  }
  try {
    std::ifstream in(argv[1], std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto d = torch::pickle_load(bytes).toGenericDict();
    AgentConfig c;
    c.obs_dim = static_cast<int>(d.at("obs_dim").toInt());
    c.act_dim = static_cast<int>(d.at("act_dim").toInt());
    c.hidden = static_cast<int>(d.at("hidden").toInt());
    c.layers = static_cast<int>(d.at("layers").toInt());
    c.log_std_min = d.at("log_std_min").toDouble();
    c.log_std_max = d.at("log_std_max").toDouble();
    const bool ibrl = d.contains("select") && d.at("select").toStringRef() == "ibrl";
    const bool ensemble = d.contains("ensemble");  // the policy is an ensemble expert
    const bool chunked = d.contains("chunk");       // the policy is a chunked expert
    c.expert_chunk = static_cast<int>(chunked ? d.at("chunk").toInt()
                                              : d.contains("expert_chunk") ? d.at("expert_chunk").toInt() : 1);
    const char* more_key = ensemble ? "ensemble" : "expert_ensemble";
    const c10::List<c10::IValue> more =
        d.contains(more_key) ? d.at(more_key).toList() : c10::List<c10::IValue>(c10::AnyType::get());
    c.expert_members = 1 + static_cast<int>(more.size());
    if (ensemble || chunked) c.expert_log_std_min = c.log_std_min;
    c.ibrl = ibrl;
    if (ibrl) {
      c.critic_norm = d.at("critic_layer_norm").toBool();
      c.expert_log_std_min = d.at("expert_log_std_min").toDouble();
    }
    Agent agent(c);
    if (!chunked) copy_parameters(*agent.actor, d.at("state_dict").toGenericDict());
    if (ensemble || chunked) {
      copy_parameters(*agent.expert, d.at("state_dict").toGenericDict());
      agent.act_as_expert(true);
    }
    if (ibrl) {
      copy_parameters(*agent.expert, d.at("expert_state_dict").toGenericDict());
      copy_parameters(*agent.critic, d.at("critic_state_dict").toGenericDict());
    }
    for (std::size_t k = 0; k < more.size(); ++k) copy_parameters(*agent.expert_more[k], more.get(k).toGenericDict());
    {
      // One normaliser for every network, as Agent::set_obs_normaliser gives them.
      torch::NoGradGuard no_grad;
      const torch::Tensor mean = d.at("obs_mean").toTensor(), scale = d.at("obs_scale").toTensor();
      std::vector<GaussianActor*> nets{&agent.actor, &agent.expert};
      for (auto& m : agent.expert_more) nets.push_back(&m);
      for (GaussianActor* a : nets) {
        (*a)->obs_mean.copy_(mean);
        (*a)->obs_scale.copy_(scale);
      }
      agent.critic->obs_mean.copy_(mean);
      agent.critic->obs_scale.copy_(scale);
    }
    const torch::Tensor channels = d.at("held_channels").toTensor().to(torch::kInt64).contiguous();
    const Eigen::VectorXd values = vec(d.at("held_values").toTensor());
    const Eigen::VectorXd low = vec(d.at("action_low").toTensor()), high = vec(d.at("action_high").toTensor());
    std::ifstream rows(argv[2]);
    std::string line;
    while (std::getline(rows, line)) {
      std::istringstream ss(line);
      std::vector<double> x;
      for (double v; ss >> v;) x.push_back(v);
      if (x.empty()) continue;
      if (static_cast<int>(x.size()) != c.obs_dim) throw lwm::Error("an input row has " + std::to_string(x.size()) +
                                                                    " values; the policy takes " + std::to_string(c.obs_dim));
      Eigen::VectorXd a = agent.act(Eigen::Map<Eigen::VectorXd>(x.data(), c.obs_dim), true);
      for (long i = 0; i < channels.numel(); ++i) a[channels.data_ptr<int64_t>()[i]] = values[i];  // sac::Env::hold
      a = low + (a.array() + 1.0).matrix().cwiseProduct(high - low) * 0.5;                     // sac::Env::to_box
      for (Eigen::Index i = 0; i < a.size(); ++i) std::printf(i ? " %.17g" : "%.17g", a[i]);
      std::printf("\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lwm_policy_probe: %s\n", e.what());
    return 1;
  }
  return 0;
}
