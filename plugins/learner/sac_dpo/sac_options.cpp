// Parsing, range checks and the fingerprint of learner/sac_dpo's options, all driven by the one
// table LWM_SAC_OPTIONS (sac_options.hpp).
#include "sac_core.hpp"
#include "sac_learner.hpp"

#include <lwm/error.hpp>

#include <cstdio>
#include <sstream>

namespace lwm::sac {

namespace {

void read(const Params& p, const char* key, std::string& v) { v = p.str(key); }
void read(const Params& p, const char* key, double& v) { v = p.num(key); }
void read(const Params& p, const char* key, bool& v) { v = p.flag(key); }
void read(const Params& p, const char* key, long& v) { v = p.integer(key); }
void read(const Params& p, const char* key, int& v) {
  const long x = p.integer(key);
  if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
    throw Error(std::string("learner/sac_dpo: ") + key + " = " + std::to_string(x) + " is out of range");
  v = static_cast<int>(x);
}

std::string text(const std::string& v) { return v; }
std::string text(bool v) { return v ? "1" : "0"; }
std::string text(long v) { return std::to_string(v); }
std::string text(int v) { return std::to_string(v); }
std::string text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

template <class T>
void check_range(const char* key, const T& v, double lo, double hi) {
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    const double x = static_cast<double>(v);
    if (!(x >= lo && x <= hi)) {
      std::ostringstream s;
      s << "learner/sac_dpo: " << key << " = " << text(v) << " is outside [" << text(lo) << ", " << text(hi) << "]";
      throw Error(s.str());
    }
  }
}

void need(bool ok, const std::string& what) {
  if (!ok) throw Error("learner/sac_dpo: " + what);
}

void need_choice(const std::string& key, const std::string& v, std::initializer_list<const char*> choices) {
  std::string all;
  for (const char* c : choices) {
    if (v == c) return;
    all += (all.empty() ? "" : ", ") + std::string(c);
  }
  need(false, key + " '" + v + "' is not one of " + all);
}

}  // namespace

LearnerOptions parse_options(const Params& p) {
  LearnerOptions o;
#define LWM_SAC_READ(name, type, kind, def, lo, hi, fp, doc) \
  read(p, #name, o.name);                                   \
  check_range(#name, o.name, lo, hi);
#define LWM_SAC_NOSEP()
  LWM_SAC_OPTIONS(LWM_SAC_READ, LWM_SAC_NOSEP)
#undef LWM_SAC_READ
#undef LWM_SAC_NOSEP
  need_choice("method", o.method, {"sac", "dpo", "bc"});
  need_choice("kl_schedule", o.kl_schedule, {"constant", "linear-decay", "gated"});
  need_choice("entropy", o.entropy, {"squashed", "gaussian"});
  need(o.target_entropy != "expert-batch" || o.method == "dpo", "target_entropy 'expert-batch' needs method dpo");
  if (o.target_entropy != "auto" && o.target_entropy != "expert" && o.target_entropy != "expert-batch") {
    std::size_t used = 0;
    bool ok = true;
    try {
      std::stod(o.target_entropy, &used);
    } catch (const std::exception&) {
      ok = false;
    }
    need(ok && used == o.target_entropy.size(), "target_entropy must be 'auto', 'expert', 'expert-batch' or a number");
  }
  need(o.log_std_min < o.log_std_max && o.expert_log_std_min < o.log_std_max,
       "log_std_min and expert_log_std_min must be below log_std_max");
  need(!o.ibrl || o.method != "sac", "ibrl needs an expert: method dpo or bc");
  return o;
}

std::string fingerprint(const LearnerOptions& o) {
  std::ostringstream s;
#define LWM_SAC_FP(name, type, kind, def, lo, hi, fp, doc) \
  if (fp) s << #name "=" << text(o.name) << " ";
#define LWM_SAC_NOSEP()
  LWM_SAC_OPTIONS(LWM_SAC_FP, LWM_SAC_NOSEP)
#undef LWM_SAC_FP
#undef LWM_SAC_NOSEP
  return s.str();
}

}  // namespace lwm::sac
