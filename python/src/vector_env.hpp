#pragma once
// n copies of one environment stepped in C++ threads (the caller releases the GIL), with
// Gymnasium's vector conventions: same-step autoreset, the final observation kept aside.
#include "env_core.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace lwm::py {

/// A fixed set of worker threads that run one job over indices 0..n-1. Thread t (the caller is
/// thread 0) always runs the indices i with i % threads() == t, so a copy stays on one thread
/// and its physics world stays in that core's cache. Errors in a job are collected and rethrown
/// (the first, by index) once every index is done.
///
/// Waking a sleeping thread costs tens of microseconds on a virtual machine, a good part of one
/// env step. So a worker that finishes spins for up to `spin` for the next job before it sleeps
/// on the condition variable, and the caller spins as long for the workers to finish: a loop
/// that calls run() again within `spin` never pays a wake-up. All shared state is under the
/// mutex; the spins only read two atomic mirrors of it.
class WorkerPool {
 public:
  static constexpr std::chrono::microseconds kDefaultSpin{500};
  /// threads in all, the caller's included (>= 1); spin >= 0 (0: sleep at once)
  explicit WorkerPool(int threads, std::chrono::microseconds spin = kDefaultSpin);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  void run(int n, const std::function<void(int)>& job);

 private:
  void work(int thread);
  void run_share(int thread, int n, const std::function<void(int)>& job);  ///< without the lock
  void finish_share();  ///< a worker's, under the lock
  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable start_, finished_;
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0, shares_done_ = 0;  ///< shares_done_: the workers' shares finished
  long generation_ = 0;
  bool stop_ = false;
  std::chrono::microseconds spin_;
  std::atomic<long> posted_{0};       ///< generation_, or -1 once stopping
  std::atomic<bool> all_done_{true};  ///< shares_done_ == workers_.size()
  std::vector<std::string> errors_;   ///< slot i written only by the thread of index i
};

/// What one vector step gives back, row i from copy i.
struct VectorStep {
  Eigen::MatrixXd obs;         ///< after autoreset for the copies that ended
  Eigen::MatrixXd final_obs;   ///< the ended copies' last observations (other rows: zeros)
  Eigen::VectorXd reward;
  std::vector<bool> terminated, truncated, success, physics_fault, ended;
  std::vector<std::map<std::string, double>> info;
  std::vector<std::uint64_t> episode_seed;  ///< the episode each copy is in after the step
};

class VectorEnvCore {
 public:
  /// Copy i is EnvCore(name, seed + i); `threads` 0: min(n, hardware threads); `spin_us`: how
  /// long idle threads spin before they sleep (WorkerPool).
  VectorEnvCore(const std::string& name, int n, std::optional<std::uint64_t> seed, bool terminate_on_success,
                const std::map<std::string, std::string>& family_options, int threads,
                long spin_us = WorkerPool::kDefaultSpin.count());
  int size() const { return static_cast<int>(envs_.size()); }
  int threads() const { return pool_->threads(); }
  EnvCore& env(int i) { return *envs_[static_cast<std::size_t>(i)]; }
  /// Copy i resets with seed + i when `seed` is given (Gymnasium's rule), else with its next seed.
  Eigen::MatrixXd reset(std::optional<std::uint64_t> seed);
  /// `actions` has one row per copy (checked before anything steps).
  VectorStep step(const Eigen::MatrixXd& actions);
  /// The bench's C++ stepping: `steps` vector steps with these actions (rows cycle), no output.
  long rollout(const Eigen::MatrixXd& actions, long steps);

 private:
  std::vector<std::unique_ptr<EnvCore>> envs_;
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace lwm::py
