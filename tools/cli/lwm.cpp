// The lwm command line: list plugins and tasks, run one unit (task × pipeline × seed), view runs.
#include "render_video.hpp"
#include "view_page.hpp"

#include <lwm/batch.hpp>
#include <lwm/pipeline.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/run_report.hpp>
#include <lwm/task.hpp>
#include <lwm/unit.hpp>

#include <boost/dll/runtime_symbol_info.hpp>
#ifdef LWM_HAVE_MPI
#include <mpi.h>
#endif
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <charconv>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <iostream>
#include <thread>
#include <sys/ioctl.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

/// <exe>/../share/lwm/<name> when installed (CMakeLists.txt), else the build's `fallback`.
fs::path installed_or(const std::string& name, const char* fallback) {
  fs::path installed = boost::dll::program_location().parent_path() / ".." / "share" / "lwm" / name;
  return fs::exists(installed) ? fs::weakly_canonical(installed) : fs::path(fallback);
}

fs::path config_dir() {
  if (const char* env = std::getenv("LWM_CONFIG"); env != nullptr && *env != '\0') return env;
  return installed_or("config", LWM_DEFAULT_CONFIG_DIR);
}

/// A pipeline or experiment argument is a file path, or the name of a file in
/// <config>/<folder>/ ("pipelines" or "experiments").
fs::path resolve_config(const std::string& arg, const std::string& folder) {
  fs::path p(arg);
  if (fs::exists(p)) return p;
  fs::path named = config_dir() / folder / (arg + ".xml");
  if (p.extension().empty() && fs::exists(named)) return named;
  std::string known;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(config_dir() / folder, ec))
    if (e.path().extension() == ".xml") known += " " + e.path().stem().string();
  throw lwm::Error("'" + arg + "' is neither a file nor a name in " + (config_dir() / folder).string() +
                   " (known:" + known + ")");
}

int list_plugins(lwm::PluginHost& host, bool verbose) {
  if (verbose) {
    std::cout << "plugin search path (in order):\n";
    for (const auto& p : host.search_path())
      std::cout << "  " << p.string() << (fs::is_directory(p) ? "" : "   (missing)") << "\n";
    std::cout << "assets: " << host.context().assets.string() << "\n\n";
  }
  std::string kind;
  for (const auto& p : host.plugins()) {
    if (p.kind != kind) {
      kind = p.kind;
      std::cout << kind << ":\n";
    }
    std::cout << "  " << p.name << " " << p.version << "  " << p.path.string() << "\n";
    if (!p.doc.empty()) std::cout << "      " << p.doc << "\n";
    for (const auto& q : p.params)
      std::cout << "      " << q.name << " (" << q.type << (q.range.empty() ? "" : " " + q.range)
                << ", default \"" << q.default_value << "\"): " << q.doc << "\n";
    if (verbose)
      for (const auto& s : p.shadows) std::cout << "      shadows " << s.string() << "\n";
  }
  if (!host.problems().empty()) {
    std::cout << "\nlibraries that could not be used:\n";
    for (const auto& pr : host.problems()) std::cout << "  " << pr << "\n";
  }
  return 0;
}

int list_tasks(lwm::PluginHost& host) {
  std::vector<std::string> sets;  // "family/set: doc: tasks"
  for (const auto& family : host.names("family")) {
    auto f = host.create<lwm::TaskFamily>("family", family);
    for (const auto& t : f->task_names()) std::cout << family << "/" << t << "\n";
    for (const auto& s : f->task_sets()) {
      std::string line = family + "/" + s.name + ": " + s.doc + ":";
      for (const auto& t : s.tasks) line += " " + t;
      sets.push_back(line);
    }
  }
  if (!sets.empty()) std::cout << "\ntask sets (<task set=\"family/set\"/> in an experiment file):\n";
  for (const auto& s : sets) std::cout << "  " << s << "\n";
  return 0;
}

/// A whole number given on the command line, within [lo, hi]; anything else (a sign where none
/// may be, a fraction, trailing text, a value out of range) is an error naming the option.
template <class T>
T parse_whole(const std::string& option, const std::string& text, T lo, T hi, const std::string& what) {
  T out{};
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, out);
  if (text.empty() || ec != std::errc() || p != end || out < lo || out > hi)
    throw lwm::Error(option + ": '" + text + "' is not " + what + " (a whole number from " + std::to_string(lo) +
                     " to " + std::to_string(hi) + ")");
  return out;
}

struct RunArgs {
  std::string task, pipeline = "lwm", out, resume;
  std::string episodes, seed;  ///< as typed; "" when not given (range-checked in run())
  std::vector<std::string> stages, sets;
  bool quiet = false;
  bool record = false;  ///< replays of every episode (lwm/replay.hpp)
};

/// The learner's progress: a bar with ETA on a terminal, otherwise a plain line every 10 s.
class ProgressDisplay {
 public:
  explicit ProgressDisplay(bool tty) : tty_(tty) {}
  void operator()(long steps, long budget, const std::string& status) {
    const auto now = std::chrono::steady_clock::now();
    if (first_ < 0) {
      first_ = steps;
      t0_ = last_ = now;
    }
    const double elapsed = std::chrono::duration<double>(now - t0_).count();
    const double rate = elapsed > 0 ? static_cast<double>(steps - first_) / elapsed : 0.0;
    std::string eta = "--";
    if (rate > 0) {
      const long s = static_cast<long>((budget - steps) / rate);
      eta = s >= 3600 ? std::to_string(s / 3600) + "h" + std::to_string(s / 60 % 60) + "m"
                      : std::to_string(s / 60) + "m" + std::to_string(s % 60) + "s";
    }
    const double frac = budget > 0 ? std::min(1.0, static_cast<double>(steps) / budget) : 1.0;
    char head[96];
    std::snprintf(head, sizeof head, "%ld/%ld steps %3.0f%%  ETA %s  ", steps, budget, 100 * frac, eta.c_str());
    const bool done = steps >= budget;
    if (tty_) {
      winsize w{};
      const int cols = ::ioctl(STDOUT_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 0 ? w.ws_col : 100;
      const int width = 24;
      std::string line = "[" + std::string(static_cast<std::size_t>(frac * width), '#') +
                         std::string(width - static_cast<std::size_t>(frac * width), '.') + "] " + head + status;
      if (static_cast<int>(line.size()) > cols - 1) line.resize(static_cast<std::size_t>(std::max(0, cols - 1)));
      std::printf("\r%s\033[K%s", line.c_str(), done ? "\n" : "");
      std::fflush(stdout);
    } else if (done || steps == first_ || std::chrono::duration<double>(now - last_).count() >= 10.0) {
      std::printf("learning %s%s\n", head, status.c_str());
      std::fflush(stdout);
      last_ = now;
    }
  }

 private:
  bool tty_;
  long first_ = -1;
  std::chrono::steady_clock::time_point t0_, last_;
};

int run(lwm::PluginHost& host, const RunArgs& a) {
  // --resume DIR: the run whose effective pipeline is DIR/pipeline.xml, continued in DIR.
  if (!a.resume.empty() && (!a.task.empty() || a.pipeline != "lwm" || !a.episodes.empty() || !a.seed.empty() ||
                            !a.stages.empty() || !a.sets.empty() || !a.out.empty()))
    throw lwm::Error("--resume DIR takes the whole configuration from DIR/pipeline.xml: give no other run options");
  std::vector<std::string> sets = a.sets;
  if (!a.episodes.empty())
    sets.push_back("run.episodes=" + std::to_string(parse_whole<int>("--episodes", a.episodes, 1,
                                                                     std::numeric_limits<int>::max(),
                                                                     "a number of episodes")));
  if (!a.seed.empty())
    sets.push_back("run.seed=" + std::to_string(parse_whole<std::uint64_t>(
                                     "--seed", a.seed, 0, std::numeric_limits<std::uint64_t>::max(), "a seed")));
  lwm::PipelineConfig config = lwm::load_pipeline(
      a.resume.empty() ? resolve_config(a.pipeline, "pipelines") : fs::path(a.resume) / "pipeline.xml");
  if (!a.task.empty()) sets.push_back("task.name=" + a.task);
  lwm::apply_overrides(config, a.stages, sets);
  lwm::validate_pipeline(config, host);
  if (config.task.value.empty()) throw lwm::Error("no task: give --task family/name");

  std::string task_dir = config.task.value;
  std::replace(task_dir.begin(), task_dir.end(), '/', '-');
  fs::path out = !a.resume.empty() ? fs::path(a.resume)
                 : a.out.empty()   ? fs::path("results") / task_dir /
                                       (config.name + "-s" + std::to_string(config.run_config.seed))
                                   : fs::path(a.out);
  fs::create_directories(out);
  lwm::write_file_atomically(out / "pipeline.xml", lwm::effective_pipeline_xml(config, host));

  const bool tty = ::isatty(STDOUT_FILENO) != 0;
  auto on_episode = [&](const lwm::EpisodeRecord& e) {
    if (a.quiet) return;
    std::printf("episode %3d  seed %20llu  %-13s  length %3d  return %8.2f  %6.3f s%s%s\n", e.index,
                static_cast<unsigned long long>(e.seed), to_string(e.status).data(), e.length, e.ret, e.wall_s,
                e.feedback.empty() || e.success ? "" : "  ", e.success ? "" : e.feedback.c_str());
    if (tty) std::fflush(stdout);
  };
  lwm::UnitOptions options;
  options.out_dir = out;
  options.on_episode = on_episode;
  options.resume = !a.resume.empty();
  options.record = a.record;
  ProgressDisplay progress(tty);
  if (!a.quiet) options.on_progress = std::ref(progress);
  lwm::RunReport report = lwm::run_unit(host, config, options);
  if (!report.program.ok && !report.program.error.empty())  // a learner-only pipeline has no program
    std::printf("program: %s\n", report.program.error.c_str());
  if (!report.episodes.empty())
    std::printf("\nworld model: %s\n", report.program.world_model_label.c_str());
  std::printf("\n%s", lwm::summary_table(report).c_str());
  lwm::write_result_file(out / "result.json", report);
  std::printf("\nresult: %s\neffective pipeline: %s\n", (out / "result.json").c_str(),
              (out / "pipeline.xml").c_str());
  if (a.record) std::printf("replays: %s (see them with `lwm view %s`)\n", (out / "replays").c_str(), out.c_str());
  return report.learning && !report.learning->ok ? 1 : 0;  // the result file keeps the planner's episodes
}

struct BatchArgs {
  std::string experiment, out, shard;
  std::string jobs;  ///< as typed; "" when not given
  bool list = false, mpi = false, record = false;
};

/// With --mpi every rank runs one shard (its rank of the world size); rank 0 writes the report
/// once all are done. Returns {rank, size}, {0, 1} without MPI.
std::pair<int, int> mpi_start(bool use) {
  if (!use) return {0, 1};
#ifdef LWM_HAVE_MPI
  MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return {rank, size};
#else
  throw lwm::Error("this lwm was built without MPI: install libopenmpi-dev (tools/install-deps) and rebuild");
#endif
}

void mpi_finish(bool use) {
#ifdef LWM_HAVE_MPI
  if (use) {
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Finalize();
  }
#endif
}

constexpr int kMaxJobs = 1024;  ///< worker processes at once, at most

int batch(lwm::PluginHost& host, const BatchArgs& a, const std::vector<std::string>& plugin_paths,
          const std::string& assets) {
  const int jobs = a.jobs.empty() ? 0 : parse_whole<int>("--jobs", a.jobs, 1, kMaxJobs, "a number of worker processes");
  lwm::Experiment e = lwm::load_experiment(resolve_config(a.experiment, "experiments"));
  std::vector<lwm::Unit> units = lwm::expand_units(e, host);
  const std::size_t all = units.size();
  if (a.mpi && !a.shard.empty()) throw lwm::Error("--mpi and --shard exclude each other: MPI ranks are the shards");
  if (!a.shard.empty()) {
    auto [k, n] = lwm::parse_shard(a.shard);
    units = lwm::shard_units(units, k, n);
  }
  auto [rank, ranks] = mpi_start(a.mpi && !a.list);
  units = lwm::shard_units(units, rank, ranks);
  lwm::BatchOptions o;
  o.out = a.out.empty() ? fs::path("results") / "batch" / e.name : fs::path(a.out);
  o.jobs = jobs > 0 ? jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / ranks);
  o.lwm = boost::dll::program_location();
  for (const auto& p : plugin_paths) o.plugin_paths.push_back(fs::absolute(p).string());
  if (!assets.empty()) o.assets = fs::absolute(assets).string();
  o.tty = ::isatty(STDERR_FILENO) != 0;
  o.record = a.record;
  if (a.list) {
    lwm::check_batch_folder(e, units, o.out);
    for (const auto& u : units)
      std::printf("%4d  %-40s %-12s seed %-4llu %s%s\n", u.index, u.task.c_str(), u.pipeline.c_str(),
                  static_cast<unsigned long long>(u.seed), (o.out / u.folder()).c_str(),
                  lwm::unit_complete(o.out / u.folder()) ? "  (complete)" : "");
    return 0;
  }
  std::printf("batch %s: %zu units (of %zu), %d jobs%s, results in %s\n", e.name.c_str(), units.size(), all,
              o.jobs, ranks > 1 ? (", rank " + std::to_string(rank) + " of " + std::to_string(ranks)).c_str() : "",
              o.out.c_str());
  std::fflush(stdout);
  auto outcomes = lwm::run_batch(e, units, o);
  int bad = 0;
  for (const auto& u : outcomes)
    if (u.status != lwm::UnitStatus::done && u.status != lwm::UnitStatus::skipped) {
      ++bad;
      std::printf("unit %s %s seed %llu: %s: %s\n", u.unit.task.c_str(), u.unit.pipeline.c_str(),
                  static_cast<unsigned long long>(u.unit.seed), to_string(u.status).data(),
                  u.detail.substr(0, u.detail.find('\n')).c_str());
    }
  mpi_finish(a.mpi);
  if (rank == 0) {
    std::printf("%s", lwm::write_report(o.out, lwm::collect_report(o.out)).c_str());
    std::printf("report: %s\n", (o.out / "report.md").c_str());
  }
  return bad == 0 ? 0 : 3;  // 3: the batch finished, some units did not
}

int report(const std::string& folder, bool figures) {
  std::printf("%s", lwm::write_report(folder, lwm::collect_report(folder)).c_str());
  std::printf("report: %s, %s\n", (fs::path(folder) / "report.md").c_str(),
              (fs::path(folder) / "report.csv").c_str());
  std::fflush(stdout);
  if (!figures) return 0;
  const std::string cmd = "/usr/bin/python3 '" + installed_or("tools", LWM_TOOLS_DIR).string() + "/plot/plot_report.py' '" + folder + "'";
  return std::system(cmd.c_str()) == 0 ? 0 : 1;
}

struct ViewArgs {
  std::string dir;
  bool serve = false;
  std::string port = "8765";
};

int view(const ViewArgs& a) {
  const int port = parse_whole<int>("--port", a.port, 0, 65535, "a TCP port (0: any free one)");
  const fs::path page = lwm_cli::write_view_page(a.dir, installed_or("tools", LWM_TOOLS_DIR) / "viewer");
  std::printf("viewer: %s (open it in a browser; it needs no server and no network)\n", page.c_str());
  std::fflush(stdout);
  return a.serve ? lwm_cli::serve_page(page, port) : 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Past a file-size limit (RLIMIT_FSIZE) a write fails with EFBIG and lwm::write_file_atomically
  // reports it, instead of SIGXFSZ killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"lwm: LLM-driven world model sandbox (LWM-DPO) - plugins, tasks, runs"};
  app.require_subcommand(1);
  std::vector<std::string> plugin_paths;
  std::string assets;
  app.add_option("--plugin-path", plugin_paths,
                 "folder searched for plugins before LWM_PLUGIN_PATH and the build's own folder")
      ->take_all();
  app.add_option("--assets", assets, "assets folder (default: LWM_ASSETS or the build's assets/)");

  auto* plugins = app.add_subcommand("plugins", "list every plugin: kind, name, version, path, parameters");
  bool verbose = false;
  plugins->add_flag("--verbose,-v", verbose, "also print the search path and libraries that failed");

  app.add_subcommand("tasks", "list every task of every family");

  auto* run_cmd = app.add_subcommand("run", "run one unit: a task with a pipeline and a seed");
  RunArgs ra;
  run_cmd->add_option("--task", ra.task, "family/task, e.g. metaworld/reach");
  run_cmd->add_option("--pipeline", ra.pipeline, "pipeline file, or a name in config/pipelines/")
      ->capture_default_str();
  run_cmd->add_option("--episodes", ra.episodes, "episodes (overrides <run episodes>)");
  run_cmd->add_option("--seed", ra.seed, "run seed (overrides <run seed>)");
  run_cmd->add_option("--out", ra.out, "result folder (default results/<family>-<task>/<pipeline>-s<seed>)");
  run_cmd->add_option("--stage", ra.stages, "SLOT=PLUGIN: put another plugin in a stage slot");
  run_cmd->add_option("--set", ra.sets, "SLOT.PARAM=VALUE: set a parameter (SLOT may be run or task)");
  run_cmd->add_flag("--quiet,-q", ra.quiet, "no per-episode lines and no learning progress");
  run_cmd->add_flag("--record", ra.record,
                    "write a replay of every episode (and learner trace) into <out>/replays, for `lwm view`");
  run_cmd->add_option("--resume", ra.resume,
                      "DIR: continue the run in DIR (its pipeline.xml) from the learner's last checkpoint");

  auto* batch_cmd = app.add_subcommand("batch", "run an experiment: tasks x pipelines x seeds, in worker processes");
  BatchArgs ba;
  batch_cmd->add_option("experiment", ba.experiment, "experiment file, or a name in config/experiments/")->required();
  batch_cmd->add_option("--out", ba.out, "batch folder (default results/batch/<experiment>)");
  batch_cmd->add_option("--jobs,-j", ba.jobs, "worker processes at once (default: the number of cores)");
  batch_cmd->add_option("--shard", ba.shard, "K/N: run only the units i with i mod N == K (job arrays)");
  batch_cmd->add_flag("--list", ba.list, "list the units (and which are complete), run nothing");
  batch_cmd->add_flag("--mpi", ba.mpi, "under mpirun: every rank runs its share of the units");
  batch_cmd->add_flag("--record", ba.record, "every unit writes replays of its episodes (lwm run --record)");

  auto* view_cmd = app.add_subcommand("view", "write RESULT_DIR/view.html: the run's replays in a browser viewer");
  ViewArgs va;
  view_cmd->add_option("result", va.dir, "result folder of `lwm run --record`")->required();
  view_cmd->add_flag("--serve", va.serve, "also serve the page on 127.0.0.1 and print its URL");
  view_cmd->add_option("--port", va.port, "port for --serve (0: any free one)")->capture_default_str();

  auto* render_cmd = app.add_subcommand("render", "draw a recorded episode offscreen: an MP4 video or PNG frames");
  lwm_cli::RenderArgs rda;
  std::string render_size = "640x480", render_episode = "0", render_fps;
  render_cmd->add_option("result", rda.dir, "result folder of `lwm run --record`")->required();
  render_cmd->add_option("--episode", render_episode, "planner episode")->capture_default_str();
  render_cmd->add_option("--replay", rda.replay, "or a replay file name in RESULT_DIR/replays (e.g. trace-00-policy.lwmr)");
  render_cmd->add_option("--camera", rda.camera, "a camera of the task's family (default: its first)");
  render_cmd->add_option("--size", render_size, "WIDTHxHEIGHT, even numbers")->capture_default_str();
  render_cmd->add_option("--fps", render_fps, "frames per second of the video (default: real time)");
  render_cmd->add_option("--out", rda.out, "the MP4 video to write");
  render_cmd->add_option("--png", rda.png, "a new folder for frame-0000.png, frame-0001.png, ...");

  auto* report_cmd = app.add_subcommand("report", "tables (Markdown, CSV) and figures from a batch folder");
  std::string report_dir;
  bool no_figures = false;
  report_cmd->add_option("folder", report_dir, "batch folder")->required();
  report_cmd->add_flag("--no-figures", no_figures, "tables only");

  CLI11_PARSE(app, argc, argv);
  try {
    lwm::HostContext ctx = lwm::PluginHost::default_context();
    if (!assets.empty()) ctx.assets = fs::absolute(assets);
    lwm::PluginHost host(lwm::PluginHost::default_search_path(plugin_paths), ctx);
    if (plugins->parsed()) return list_plugins(host, verbose);
    if (app.got_subcommand("tasks")) return list_tasks(host);
    if (run_cmd->parsed()) return run(host, ra);
    if (batch_cmd->parsed()) return batch(host, ba, plugin_paths, assets);
    if (report_cmd->parsed()) return report(report_dir, !no_figures);
    if (view_cmd->parsed()) return view(va);
    if (render_cmd->parsed()) {
      lwm_cli::parse_size(render_size, rda.width, rda.height);
      rda.episode = parse_whole<int>("--episode", render_episode, 0, std::numeric_limits<int>::max(), "an episode index");
      if (!render_fps.empty()) rda.fps = parse_whole<int>("--fps", render_fps, 1, 1000, "frames per second");
      return lwm_cli::render_command(rda);
    }
  } catch (const lwm::Error& e) {
    std::fprintf(stderr, "lwm: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lwm: unexpected error: %s\n", e.what());
    return 1;
  }
  return 0;
}
