// learner/sac_dpo's ParamTable, built from the one list LWM_SAC_OPTIONS (sac_options.hpp), and
// the rules between options that a range cannot say.
#include "sac_core.hpp"
#include "sac_learner.hpp"

#include <lwm/error.hpp>

namespace lwm::sac {

namespace {

void need(bool ok, const char* key, const std::string& what) {
  if (!ok) throw ParamError(key, what);
}

}  // namespace

const ParamTable<LearnerOptions>& options_table() {
  static const ParamTable<LearnerOptions> table = [] {
    ParamTable<LearnerOptions> t;
#define LWM_SAC_ADD(name, type, def, range, fp, doc) t.add(#name, &LearnerOptions::name, def, range, doc, fp);
#define LWM_SAC_NOSEP()
    LWM_SAC_OPTIONS(LWM_SAC_ADD, LWM_SAC_NOSEP)
#undef LWM_SAC_ADD
#undef LWM_SAC_NOSEP
    return t;
  }();
  return table;
}

LearnerOptions parse_options(const Params& p) {
  LearnerOptions o = options_table().parse(p);
  need(o.target_entropy != "expert-batch" || o.method == "dpo", "target_entropy", "'expert-batch' needs method dpo");
  if (o.target_entropy != "auto" && o.target_entropy != "expert" && o.target_entropy != "expert-batch") {
    std::size_t used = 0;
    bool ok = true;
    try {
      std::stod(o.target_entropy, &used);
    } catch (const std::exception&) {
      ok = false;
    }
    need(ok && used == o.target_entropy.size(), "target_entropy", "must be 'auto', 'expert', 'expert-batch' or a number");
  }
  need(o.log_std_min < o.log_std_max && o.expert_log_std_min < o.log_std_max, "log_std_min",
       "log_std_min and expert_log_std_min must be below log_std_max");
  need(!o.ibrl || o.method != "sac", "ibrl", "ibrl needs an expert: method dpo or bc");
  need(o.expert_chunk == 1 || (!o.dagger && !o.expert_distil), "expert_chunk",
       "an expert of action chunks works with neither dagger nor expert_distil (both fit one action per state)");
  need(o.bc_loss == "likelihood" || !o.dagger, "bc_loss", "dagger's BC steps fit by likelihood: use bc_loss likelihood");
  return o;
}

std::string fingerprint(const LearnerOptions& o) { return options_table().fingerprint(o); }

}  // namespace lwm::sac
