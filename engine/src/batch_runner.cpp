#include <lwm/batch.hpp>

#include <lwm/run_report.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace lwm {

namespace {

std::string tail_of(const fs::path& file, std::size_t bytes = 2000) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  return t.size() > bytes ? "..." + t.substr(t.size() - bytes) : t;
}

/// The pipeline argument a worker gets: a path relative to the experiment file when that file
/// exists, else the name (resolved by `lwm run` in config/pipelines/).
std::string pipeline_argument(const Experiment& e, const std::string& p) {
  fs::path rel = fs::path(e.file).parent_path() / p;
  if (!e.file.empty() && fs::exists(rel) && fs::is_regular_file(rel)) return fs::absolute(rel).string();
  return p;
}

pid_t start_worker(const Experiment& e, const Unit& u, const BatchOptions& o, const fs::path& dir) {
  std::vector<std::string> args = {o.lwm.string()};
  for (const auto& p : o.plugin_paths) args.insert(args.end(), {"--plugin-path", p});
  if (!o.assets.empty()) args.insert(args.end(), {"--assets", o.assets});
  args.insert(args.end(), {"run", "--task", u.task, "--pipeline", pipeline_argument(e, u.pipeline),
                           "--seed", std::to_string(u.seed), "--out", dir.string(), "--quiet"});
  for (const auto& s : e.sets_for(u.task, u.pipeline)) args.insert(args.end(), {"--set", s});
  if (o.record) args.push_back("--record");
  const std::string out = (dir / "stdout.log").string(), err = (dir / "stderr.log").string();
  const pid_t parent = ::getpid();
  pid_t pid = ::fork();
  if (pid != 0) return pid;  // parent (or -1)
  // Child: die with the batch, log to the unit folder, become `lwm run`.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(125);
  int fo = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  int fe = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fo >= 0) ::dup2(fo, STDOUT_FILENO);
  if (fe >= 0) ::dup2(fe, STDERR_FILENO);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  std::fprintf(stderr, "cannot run %s: %s\n", argv[0], std::strerror(errno));
  ::_exit(127);
}

void write_status(const fs::path& dir, const UnitOutcome& o) {
  nlohmann::json j = {{"format", "lwm-unit-status-1"},
                      {"task", o.unit.task},
                      {"pipeline", o.unit.pipeline},
                      {"seed", o.unit.seed},
                      {"status", to_string(o.status)},
                      {"detail", o.detail},
                      {"wall_s", o.wall_s}};
  write_file_atomically(dir / "status.json", j.dump(1) + "\n");
}

std::string duration(double s) {
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", int(s / 3600), int(s / 60) % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", int(s / 60), int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

}  // namespace

std::vector<UnitOutcome> run_batch(const Experiment& e, const std::vector<Unit>& units, const BatchOptions& o) {
  check_batch_folder(e, units, o.out);  // before anything is written
  write_file_atomically(o.out / "batch.json",
                        nlohmann::json{{"format", "lwm-batch-1"}, {"experiment", e.name}, {"file", e.file}}.dump(1) +
                            "\n");
  std::vector<UnitOutcome> outcomes;
  std::vector<Unit> queue;
  for (const auto& u : units) {
    if (unit_complete(o.out / u.folder())) outcomes.push_back({u, UnitStatus::skipped, "", 0});
    else queue.push_back(u);
  }
  struct Running {
    Unit unit;
    Clock::time_point start;
    bool timed_out = false;
  };
  std::map<pid_t, Running> running;
  const auto t0 = Clock::now();
  std::size_t next = 0, finished = 0, failures = 0;
  const std::size_t todo = queue.size(), skipped = outcomes.size();
  auto progress = [&](bool force) {
    const double el = std::chrono::duration<double>(Clock::now() - t0).count();
    const double eta = finished > 0 ? el / finished * (todo - finished) : 0;
    char line[200];
    std::snprintf(line, sizeof line, "batch %s: %zu/%zu units done, %zu failed, %zu running, %zu skipped, %s elapsed%s%s",
                  e.name.c_str(), finished, todo, failures, running.size(), skipped, duration(el).c_str(),
                  finished > 0 ? ", ETA " : "", finished > 0 ? duration(eta).c_str() : "");
    if (o.tty) {
      std::fprintf(stderr, "\r%-150s", line);
      if (force) std::fprintf(stderr, "\n");
    } else if (force) {
      std::fprintf(stderr, "%s\n", line);
    }
    std::fflush(stderr);
  };
  progress(false);
  while (next < queue.size() || !running.empty()) {
    while (next < queue.size() && static_cast<int>(running.size()) < std::max(1, o.jobs)) {
      const Unit& u = queue[next++];
      const fs::path dir = o.out / u.folder();
      fs::create_directories(dir);
      fs::remove(dir / "status.json");
      write_file_atomically(dir / "unit.json", unit_identity(e, u).dump(1) + "\n");
      pid_t pid = start_worker(e, u, o, dir);
      if (pid < 0) {
        UnitOutcome out{u, UnitStatus::failed, std::string("fork failed: ") + std::strerror(errno), 0};
        write_status(dir, out);
        outcomes.push_back(out);
        ++finished;
        ++failures;
        continue;
      }
      running[pid] = {u, Clock::now()};
    }
    int status = 0;
    pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      // Nothing ended: enforce time limits, then wait a little.
      if (e.unit_timeout_s > 0)
        for (auto& [p, r] : running)
          if (!r.timed_out && std::chrono::duration<double>(Clock::now() - r.start).count() > e.unit_timeout_s) {
            r.timed_out = true;
            ::kill(p, SIGKILL);
          }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (o.tty) progress(false);
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    Running r = it->second;
    running.erase(it);
    const fs::path dir = o.out / r.unit.folder();
    UnitOutcome out{r.unit, UnitStatus::done, "", std::chrono::duration<double>(Clock::now() - r.start).count()};
    if (r.timed_out) {
      out.status = UnitStatus::timed_out;
      out.detail = "killed after the unit time limit of " + std::to_string(e.unit_timeout_s) + " s";
    } else if (WIFSIGNALED(status)) {
      out.status = UnitStatus::crashed;
      out.detail = std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                   strsignal(WTERMSIG(status)) + ")";
    } else if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
      out.status = UnitStatus::failed;
      out.detail = "exit code " + std::to_string(WEXITSTATUS(status));
    } else if (!unit_complete(dir)) {
      out.status = UnitStatus::failed;
      out.detail = "exited without a complete result file";
    }
    if (out.status == UnitStatus::failed)
      if (const std::string why = learning_error(dir); !why.empty()) out.detail = "the learner failed: " + why;
    if (out.status != UnitStatus::done) {
      out.detail += "\nstderr (tail):\n" + tail_of(dir / "stderr.log");
      write_status(dir, out);
      ++failures;
    }
    ++finished;
    outcomes.push_back(out);
    progress(!o.tty);
  }
  progress(true);
  std::sort(outcomes.begin(), outcomes.end(),
            [](const UnitOutcome& a, const UnitOutcome& b) { return a.unit.index < b.unit.index; });
  return outcomes;
}

}  // namespace lwm
