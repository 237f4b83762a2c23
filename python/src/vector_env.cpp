#include "vector_env.hpp"

#include <algorithm>

namespace lwm::py {

namespace {

// Spins until ready() or `limit` has passed; true if ready.
template <class Ready>
bool spin_until(Ready ready, std::chrono::microseconds limit) {
  if (limit.count() <= 0) return ready();
  const auto end = std::chrono::steady_clock::now() + limit;
  for (int i = 0;; ++i) {
    if (ready()) return true;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
    if ((i & 63) == 63 && std::chrono::steady_clock::now() >= end) return ready();
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads, std::chrono::microseconds spin) : spin_(spin) {
  if (spin.count() < 0) throw Error("WorkerPool: spin must be 0 or more microseconds");
  for (int t = 1; t < std::max(1, threads); ++t) workers_.emplace_back([this, t] { work(t); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
    posted_.store(-1, std::memory_order_release);
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

void WorkerPool::run_share(int thread, int n, const std::function<void(int)>& job) {
  for (int i = thread; i < n; i += threads()) {
    try {
      job(i);
    } catch (const std::exception& e) {
      std::string error = e.what();
      errors_[static_cast<std::size_t>(i)] = error.empty() ? "an error without a message" : error;
    }
  }
}

void WorkerPool::finish_share() {
  if (++shares_done_ == static_cast<int>(workers_.size())) {
    all_done_.store(true, std::memory_order_release);
    finished_.notify_all();
  }
}

void WorkerPool::work(int thread) {
  long seen = 0;
  std::unique_lock<std::mutex> lock(m_);
  for (;;) {
    lock.unlock();
    spin_until([&] { return posted_.load(std::memory_order_acquire) != seen; }, spin_);
    lock.lock();
    start_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    const auto* job = job_;
    const int n = n_;
    lock.unlock();
    run_share(thread, n, *job);
    lock.lock();
    finish_share();
  }
}

void WorkerPool::run(int n, const std::function<void(int)>& job) {
  std::unique_lock<std::mutex> lock(m_);
  job_ = &job;
  n_ = n;
  shares_done_ = 0;
  errors_.assign(static_cast<std::size_t>(n), std::string());
  all_done_.store(workers_.empty(), std::memory_order_relaxed);
  posted_.store(++generation_, std::memory_order_release);
  lock.unlock();
  start_.notify_all();
  run_share(0, n, job);
  spin_until([&] { return all_done_.load(std::memory_order_acquire); }, spin_);
  lock.lock();
  finished_.wait(lock, [&] { return shares_done_ == static_cast<int>(workers_.size()); });
  job_ = nullptr;
  for (std::size_t i = 0; i < errors_.size(); ++i)
    if (!errors_[i].empty()) throw Error("copy " + std::to_string(i) + ": " + errors_[i]);
}

VectorEnvCore::VectorEnvCore(const std::string& name, int n, std::optional<std::uint64_t> seed,
                             bool terminate_on_success, const std::map<std::string, std::string>& family_options,
                             int threads, long spin_us) {
  if (n < 1) throw Error("VectorEnv needs at least one copy (n = " + std::to_string(n) + ")");
  if (threads < 0) throw Error("threads must be 0 (one per copy, up to the cores) or more");
  if (spin_us < 0 || spin_us > 1000000) throw Error("spin_us must be in [0, 1000000] (got " + std::to_string(spin_us) + ")");
  for (int i = 0; i < n; ++i) {
    std::optional<std::uint64_t> s;
    if (seed) s = *seed + static_cast<std::uint64_t>(i);
    envs_.push_back(std::make_unique<EnvCore>(name, s, terminate_on_success, family_options));
  }
  const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  pool_ = std::make_unique<WorkerPool>(threads > 0 ? std::min(threads, n) : std::min(n, hw),
                                       std::chrono::microseconds(spin_us));
}

Eigen::MatrixXd VectorEnvCore::reset(std::optional<std::uint64_t> seed) {
  Eigen::MatrixXd obs(size(), envs_[0]->obs_dim());
  pool_->run(size(), [&](int i) {
    std::optional<std::uint64_t> s;
    if (seed) s = *seed + static_cast<std::uint64_t>(i);
    obs.row(i) = envs_[static_cast<std::size_t>(i)]->reset(s).transpose();
  });
  return obs;
}

VectorStep VectorEnvCore::step(const Eigen::MatrixXd& actions) {
  const int n = size();
  if (actions.rows() != n || actions.cols() != envs_[0]->act_dim())
    throw Error("actions has shape (" + std::to_string(actions.rows()) + ", " + std::to_string(actions.cols()) +
                "); this VectorEnv takes (" + std::to_string(n) + ", " + std::to_string(envs_[0]->act_dim()) + ")");
  for (int i = 0; i < n; ++i) {
    try {
      envs_[static_cast<std::size_t>(i)]->check_action(actions.row(i).transpose());
    } catch (const Error& e) {
      throw Error("actions[" + std::to_string(i) + "]: " + e.what());
    }
  }
  VectorStep out;
  const int d = envs_[0]->obs_dim();
  out.obs.resize(n, d);
  out.final_obs = Eigen::MatrixXd::Zero(n, d);
  out.reward.resize(n);
  out.terminated.assign(n, false);
  out.truncated = out.success = out.physics_fault = out.ended = out.terminated;
  out.info.resize(static_cast<std::size_t>(n));
  out.episode_seed.resize(static_cast<std::size_t>(n));
  // Each job writes only its own rows and slots; vector<bool> packs bits, so flags go through
  // per-copy bytes.
  std::vector<unsigned char> flags(static_cast<std::size_t>(n) * 5, 0);
  pool_->run(n, [&](int i) {
    EnvCore& e = *envs_[static_cast<std::size_t>(i)];
    if (e.needs_reset()) e.reset(std::nullopt);  // a copy never reset yet
    EnvStep r = e.step(actions.row(i).transpose());
    unsigned char* f = &flags[static_cast<std::size_t>(i) * 5];
    f[0] = r.terminated, f[1] = r.truncated, f[2] = r.success, f[3] = r.physics_fault;
    out.reward[i] = r.reward;
    out.info[static_cast<std::size_t>(i)] = std::move(r.info);
    if (r.terminated || r.truncated) {
      f[4] = 1;
      out.final_obs.row(i) = r.obs.transpose();
      out.obs.row(i) = e.reset(std::nullopt).transpose();
    } else {
      out.obs.row(i) = r.obs.transpose();
    }
    out.episode_seed[static_cast<std::size_t>(i)] = e.episode_seed();
  });
  for (int i = 0; i < n; ++i) {
    const unsigned char* f = &flags[static_cast<std::size_t>(i) * 5];
    out.terminated[i] = f[0], out.truncated[i] = f[1], out.success[i] = f[2], out.physics_fault[i] = f[3],
    out.ended[i] = f[4];
  }
  return out;
}

long VectorEnvCore::rollout(const Eigen::MatrixXd& actions, long steps) {
  if (actions.cols() != envs_[0]->act_dim() || actions.rows() < 1)
    throw Error("rollout: actions must have rows of " + std::to_string(envs_[0]->act_dim()) + " values");
  const long per = steps;
  pool_->run(size(), [&](int i) {
    EnvCore& e = *envs_[static_cast<std::size_t>(i)];
    for (long k = 0; k < per; ++k) {
      if (e.needs_reset()) e.reset(std::nullopt);
      e.step(actions.row((k + i) % actions.rows()).transpose());
    }
  });
  return per * size();
}

}  // namespace lwm::py
