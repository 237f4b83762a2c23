// learner/sac_dpo: the paper's learning stage. A BC expert π^E on the planner's demonstrations
// D_p and a SAC actor π trained with −γ·KL(π‖π^E) (method dpo), plain SAC (sac), or SAC plus a BC
// loss on D_p (bc, the paper's ablation). This file holds the manifest only; libtorch code lives
// in sac_core.cpp and sac_learner.cpp.
#include "sac_learner.hpp"

#include <lwm/error.hpp>

namespace {

class SacDpoLearner final : public lwm::Learner {
 public:
  SacDpoLearner(const lwm::Params& p, const lwm::HostContext&) : options_(lwm::sac::parse_options(p)) {}

  lwm::LearnResult learn(const lwm::LearnRequest& request) override {
    try {
      return lwm::sac::learn(options_, request);
    } catch (const std::exception& e) {
      lwm::LearnResult r;
      r.error = std::string("learner/sac_dpo: ") + e.what();
      return r;
    }
  }

 private:
  lwm::sac::LearnerOptions options_;
};

}  // namespace

LWM_PLUGIN_TABLE(SacDpoLearner, "learner", "sac_dpo", "2.0.0",
                 "SAC with a BC expert and the distillation term -gamma*KL(pi||pi_E) (LWM-DPO), on libtorch",
                 lwm::sac::options_table());
