#include "vector_env.hpp"

#include <algorithm>

namespace lwm::py {

WorkerPool::WorkerPool(int threads) {
  for (int i = 1; i < std::max(1, threads); ++i) workers_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

void WorkerPool::drain(std::unique_lock<std::mutex>& lock) {
  while (next_ < n_) {
    const int i = next_++;
    ++busy_;
    lock.unlock();
    std::string error;
    try {
      (*job_)(i);
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) error = "an error without a message";
    }
    lock.lock();
    --busy_;
    ++done_;
    if (!error.empty()) errors_[static_cast<std::size_t>(i)] = error;
  }
  if (done_ == n_ && busy_ == 0) finished_.notify_all();
}

void WorkerPool::work() {
  long seen = 0;
  std::unique_lock<std::mutex> lock(m_);
  for (;;) {
    start_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    drain(lock);
  }
}

void WorkerPool::run(int n, const std::function<void(int)>& job) {
  std::unique_lock<std::mutex> lock(m_);
  job_ = &job;
  n_ = n;
  next_ = done_ = 0;
  errors_.assign(static_cast<std::size_t>(n), std::string());
  ++generation_;
  start_.notify_all();
  drain(lock);
  finished_.wait(lock, [&] { return done_ == n_ && busy_ == 0; });
  job_ = nullptr;
  for (std::size_t i = 0; i < errors_.size(); ++i)
    if (!errors_[i].empty()) throw Error("copy " + std::to_string(i) + ": " + errors_[i]);
}

VectorEnvCore::VectorEnvCore(const std::string& name, int n, std::optional<std::uint64_t> seed,
                             bool terminate_on_success, const std::map<std::string, std::string>& family_options,
                             int threads) {
  if (n < 1) throw Error("VectorEnv needs at least one copy (n = " + std::to_string(n) + ")");
  if (threads < 0) throw Error("threads must be 0 (one per copy, up to the cores) or more");
  for (int i = 0; i < n; ++i) {
    std::optional<std::uint64_t> s;
    if (seed) s = *seed + static_cast<std::uint64_t>(i);
    envs_.push_back(std::make_unique<EnvCore>(name, s, terminate_on_success, family_options));
  }
  const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  pool_ = std::make_unique<WorkerPool>(threads > 0 ? std::min(threads, n) : std::min(n, hw));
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
