// Action chunks of learner/sac_dpo's expert (sac_core.hpp, expert_chunk): the BC targets of an
// expert that predicts several actions from one state, and ACT's temporal ensemble that acts
// with it (docs/learning.md, "LWM-DPO+").
#include "sac_core.hpp"

#include <lwm/error.hpp>

#include <numeric>

namespace lwm::sac {

ChunkTargets chunk_targets(const torch::Tensor& act, const std::vector<long>& episode_lengths, int chunk) {
  const long n = act.size(0), a = act.size(1);
  if (chunk < 1) throw Error("a chunk holds at least one action");
  if (std::accumulate(episode_lengths.begin(), episode_lengths.end(), 0L) != n)
    throw Error("chunk_targets: the episodes' lengths do not add up to the rows of actions");
  ChunkTargets out{torch::zeros({n, chunk * a}, act.options()), torch::zeros({n, chunk}, act.options())};
  long start = 0;
  for (const long len : episode_lengths) {
    for (int h = 0; h < chunk && h < len; ++h) {
      // Rows start .. start+len−h−1 of this episode take the action h steps after their own.
      out.act.narrow(0, start, len - h).narrow(1, h * a, a).copy_(act.narrow(0, start + h, len - h));
      out.mask.narrow(0, start, len - h).select(1, h).fill_(1.0);
    }
    start += len;
  }
  return out;
}

torch::Tensor ChunkMemory::next(long t, const torch::Tensor& prediction) {
  if (prediction.dim() != 2 || prediction.size(0) != chunk_) throw Error("a prediction must hold one row per chunk step");
  while (!made_.empty() && made_.front().first <= t - chunk_) made_.pop_front();
  if (!made_.empty() && made_.back().first >= t) throw Error("ChunkMemory: steps must increase within an episode");
  made_.emplace_back(t, prediction);
  torch::Tensor sum = torch::zeros({prediction.size(1)}, prediction.options());
  for (const auto& [s, p] : made_) sum += p[t - s];
  return sum / static_cast<double>(made_.size());
}

}  // namespace lwm::sac
