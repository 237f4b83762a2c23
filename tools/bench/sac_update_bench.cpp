// SAC (and DPO) updates per second of learner/sac_dpo, against a floor measured in the same run:
// the time of the update's matrix multiplies alone, each timed with torch::mm at its own shape and
// operand layout. floor/update says how much of an update is GEMM; the rest is libtorch's per-op
// overhead, element-wise work and the optimisers. Then it counts the op calls of a dpo update (over
// --profile updates) and prices them at the cost of one op call. Timings are CPU time of the thread.
//
//   lwm_bench_sac [--hidden 256] [--layers 2] [--batch 256] [--obs 39] [--act 4] [--threads 1]
//                 [--seconds 4] [--rounds 4] [--profile 200]
#include "sac_core.hpp"

#include <torch/csrc/autograd/profiler_legacy.h>

#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <map>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

using namespace lwm::sac;

namespace {

/// One matrix multiply C[m×n] = op(A)[m×k] · op(B)[k×n]; ta/tb: that operand is a transposed view.
struct Gemm {
  long m, k, n;
  bool ta, tb;
  bool operator<(const Gemm& o) const { return std::tie(m, k, n, ta, tb) < std::tie(o.m, o.k, o.n, o.ta, o.tb); }
  double flops() const { return 2.0 * m * k * n; }
};

/// The GEMMs of an MLP with layer widths dims[0] → ... → dims.back() at batch b, as torch's Linear
/// runs them: forward in·Wᵀ; backward grad_in = grad_out·W and grad_W = grad_outᵀ·in.
void forward(std::map<Gemm, int>& g, const std::vector<long>& dims, long b) {
  for (std::size_t i = 0; i + 1 < dims.size(); ++i) ++g[{b, dims[i], dims[i + 1], false, true}];
}
void backward(std::map<Gemm, int>& g, const std::vector<long>& dims, long b, bool weights, bool first_input) {
  for (std::size_t i = 0; i + 1 < dims.size(); ++i) {
    if (weights) ++g[{dims[i + 1], b, dims[i], true, false}];
    if (i > 0 || first_input) ++g[{b, dims[i + 1], dims[i], false, false}];
  }
}

/// What Agent::update multiplies: critic step (actor on s', two target Qs, two Qs forward and
/// backward), actor step (actor forward, two frozen Qs forward and backward to the action, actor
/// backward), plus the expert's forward for dpo.
std::map<Gemm, int> update_gemms(long obs, long act, long hidden, int layers, long b, bool dpo) {
  std::vector<long> actor{obs}, q{obs + act};
  for (int l = 0; l < layers; ++l) {
    actor.push_back(hidden);
    q.push_back(hidden);
  }
  actor.push_back(2 * act);
  q.push_back(1);
  std::map<Gemm, int> g;
  forward(g, actor, b);  // a' ~ π(s')
  for (int i = 0; i < 2; ++i) forward(g, q, b);  // target Qs
  for (int i = 0; i < 2; ++i) {
    forward(g, q, b);
    backward(g, q, b, true, false);
  }
  forward(g, actor, b);  // ã ~ π(s)
  for (int i = 0; i < 2; ++i) {
    forward(g, q, b);
    backward(g, q, b, false, true);  // to the action only
  }
  backward(g, actor, b, true, false);
  if (dpo) forward(g, actor, b);  // π^E(s)
  return g;
}

/// CPU time of this thread, in seconds. Both columns are timed in it, so that other processes on a
/// shared machine do not count (wall time would include the time this thread waits for a core).
double cpu_now() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double seconds_since(double t0) { return cpu_now() - t0; }

/// Best of three timings of one torch::mm at this shape and layout, in seconds.
double time_mm(const Gemm& s) {
  const torch::Tensor a = s.ta ? torch::randn({s.k, s.m}).t() : torch::randn({s.m, s.k});
  const torch::Tensor b = s.tb ? torch::randn({s.n, s.k}).t() : torch::randn({s.k, s.n});
  torch::Tensor c = torch::mm(a, b);
  double best = 1e30;
  for (int trial = 0; trial < 3; ++trial) {
    long reps = 0;
    const double t0 = cpu_now();
    do {
      for (int i = 0; i < 16; ++i) c = torch::mm(a, b);
      reps += 16;
    } while (seconds_since(t0) < 0.05);
    best = std::min(best, seconds_since(t0) / reps);
  }
  return best;
}

struct Measured {
  double update_s, floor_s, gflop;
  int gemms;
};

/// An agent and a replay buffer of random transitions at the bench's sizes, warmed up.
struct Setup {
  Setup(Method method, long obs, long act, long hidden, int layers, long batch_)
      : agent(config(method, obs, act, hidden, layers)), buf(static_cast<int>(obs), static_cast<int>(act), 20000),
        batch(batch_) {
    for (int i = 0; i < 20000; ++i)
      buf.add(Eigen::VectorXd::Random(obs), Eigen::VectorXd::Random(act), 1.0, Eigen::VectorXd::Random(obs),
              i % 50 == 0);
    for (int i = 0; i < 20; ++i) update();
  }
  static AgentConfig config(Method method, long obs, long act, long hidden, int layers) {
    AgentConfig c;
    c.obs_dim = static_cast<int>(obs);
    c.act_dim = static_cast<int>(act);
    c.hidden = static_cast<int>(hidden);
    c.layers = layers;
    c.target_entropy = -static_cast<double>(act);
    c.method = method;
    c.seed = 1;
    return c;
  }
  void update() { agent.update(buf.sample(batch, agent.gen), nullptr, 0.1, false); }
  Agent agent;
  ReplayBuffer buf;
  long batch;
};

/// The update's time is the best of `rounds` rounds of seconds/rounds each (the mean per update
/// within a round), as the floor's is the best of three trials per shape: other work on the
/// machine only ever adds time, to either column.
Measured measure(Method method, long obs, long act, long hidden, int layers, long batch, double seconds, int rounds) {
  Setup setup(method, obs, act, hidden, layers, batch);
  Measured m{1e30, 0, 0, 0};
  for (int r = 0; r < rounds; ++r) {
    long n = 0;
    const double t0 = cpu_now();
    do {
      for (int i = 0; i < 10; ++i) setup.update();
      n += 10;
    } while (seconds_since(t0) < seconds / rounds);
    m.update_s = std::min(m.update_s, seconds_since(t0) / n);
  }
  for (const auto& [shape, count] : update_gemms(obs, act, hidden, layers, batch, method == Method::Dpo)) {
    m.floor_s += count * time_mm(shape);
    m.gflop += count * shape.flops() / 1e9;
    m.gemms += count;
  }
  return m;
}

/// Where the rest of an update goes: how many libtorch ops it calls (counted by libtorch's legacy
/// profiler over `n` updates; its timings are not used, it slows every op down several times),
/// times the fixed cost of one op call, measured on a one-element add.
void count_ops(Method method, long obs, long act, long hidden, int layers, long batch, int n, double update_s,
               double floor_s) {
  namespace prof = torch::autograd::profiler;
  Setup setup(method, obs, act, hidden, layers, batch);
  std::map<std::string, long> calls;
  long top_level = 0, all = 0;
  {
    prof::TLSLegacyProfilerGuard guard(
        torch::profiler::impl::ProfilerConfig(torch::profiler::impl::ProfilerState::CPU),
        [&](const prof::thread_event_lists& lists) {
          for (const auto& list : lists) {
            int depth = 0;
            for (const auto& e : list) {
              if (e.kind() == prof::EventKind::PushRange) {
                if (depth++ == 0) ++top_level;
                ++all;
                ++calls[e.name()];
              } else if (e.kind() == prof::EventKind::PopRange && depth > 0) {
                --depth;
              }
            }
          }
        });
    for (int i = 0; i < n; ++i) setup.update();
  }
  const torch::Tensor x = torch::zeros({1});
  torch::Tensor y = x + 1.0;
  double per_op = 1e30;
  for (int trial = 0; trial < 3; ++trial) {
    const double t0 = cpu_now();
    for (int i = 0; i < 20000; ++i) y = x + 1.0;
    per_op = std::min(per_op, seconds_since(t0) / 20000);
  }
  std::vector<std::pair<std::string, long>> rows(calls.begin(), calls.end());
  std::sort(rows.begin(), rows.end(), [](const auto& p, const auto& q) { return p.second > q.second; });
  const double ops = static_cast<double>(top_level) / n;
  std::printf("\nwhere the rest of a %s update goes: %.2f ms beyond the GEMM floor\n", method_name(method).c_str(),
              1e3 * (update_s - floor_s));
  std::printf("  %.0f op calls per update (%.0f counting the ops they call); one op call costs %.1f us "
              "(a one-element add), so dispatch alone is about %.2f ms\n",
              ops, static_cast<double>(all) / n, 1e6 * per_op, 1e3 * ops * per_op);
  std::printf("  most called:");
  for (std::size_t i = 0; i < rows.size() && i < 8; ++i)
    std::printf(" %s %.0f%s", rows[i].first.c_str(), static_cast<double>(rows[i].second) / n, i + 1 < 8 ? "," : "\n");
}

}  // namespace

int main(int argc, char** argv) {
  long hidden = 256, batch = 256, obs = 39, act = 4;
  int layers = 2, threads = 1;
  double seconds = 4;
  int rounds = 4;
  int profiled = 200;
  bool flush = false;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const char* v = argv[i + 1];
    if (k == "--hidden") hidden = std::atol(v);
    else if (k == "--layers") layers = std::atoi(v);
    else if (k == "--batch") batch = std::atol(v);
    else if (k == "--obs") obs = std::atol(v);
    else if (k == "--act") act = std::atol(v);
    else if (k == "--threads") threads = std::atoi(v);
    else if (k == "--seconds") seconds = std::atof(v);
    else if (k == "--rounds") rounds = std::max(1, std::atoi(v));
    else if (k == "--profile") profiled = std::atoi(v);
    else if (k == "--flush-denormal") flush = std::atoi(v) != 0;
    else {
      std::fprintf(stderr, "lwm_bench_sac: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  set_threads(threads);
  keep_freed_memory();  // as the learner does
  at::globalContext().setFlushDenormal(flush);
  double load = -1;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1;
    std::fclose(f);
  }
  std::printf("machine: %u hardware threads, load average %.2f before the run (other work skews both columns)\n",
              std::thread::hardware_concurrency(), load);
  std::printf("learner/sac_dpo update: hidden %ld x %d, batch %ld, obs %ld, act %ld, %d thread(s)\n", hidden, layers,
              batch, obs, act, threads);
  std::printf("| update | updates/s | ms/update | GEMMs | GFLOP | GEMM floor ms | GEMM GFLOP/s | floor/update |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  Measured last{};
  for (Method m : {Method::Sac, Method::Dpo}) {
    const Measured r = measure(m, obs, act, hidden, layers, batch, seconds, rounds);
    std::printf("| %s | %.1f | %.2f | %d | %.3f | %.2f | %.1f | %.2f |\n", method_name(m).c_str(), 1.0 / r.update_s,
                1e3 * r.update_s, r.gemms, r.gflop, 1e3 * r.floor_s, r.gflop / r.floor_s, r.floor_s / r.update_s);
    std::fflush(stdout);
    last = r;
  }
  std::printf("floor/update: the share of an update that its matrix multiplies alone take (target >= 0.7)\n");
  if (profiled > 0) count_ops(Method::Dpo, obs, act, hidden, layers, batch, profiled, last.update_s, last.floor_s);
  return 0;
}
