#pragma once
// Batches: an experiment file names tasks (names or patterns), pipelines and seeds; each
// (task, pipeline, seed) is a unit with its own folder and result file. Units run as separate
// worker processes (`lwm run`), so a crash inside a plugin costs one unit, never the batch.
//
//   <experiment name="quick">
//     <task name="metaworld/reach"/>           repeatable; "family/*" or "*/*" patterns allowed
//     <pipeline name="lwm"/>                   repeatable; a name in config/pipelines/ or a path
//     <seeds first="0" count="3"/>             or <seeds list="0 4 7"/>
//     <set key="run.episodes" value="10"/>     repeatable; --set overrides for every unit
//     <limits unit_timeout_s="3600"/>          optional
//   </experiment>
#include <lwm/outcomes.hpp>
#include <lwm/plugin_host.hpp>

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lwm {

/// One <set>: an override for every unit, or, with pipeline="a b", for the units of those
/// pipelines only (e.g. learner settings next to a pipeline without a learner).
struct ExperimentSet {
  std::string assignment;              ///< "SLOT.PARAM=VALUE"
  std::vector<std::string> pipelines;  ///< as written in <pipeline name>; empty: all
  std::vector<std::string> tasks;      ///< "family/task" names among the experiment's; empty: all
  int line = 0;                        ///< in the experiment file, for errors
};

/// One <task>: a name or pattern (name="metaworld/reach", "metaworld/*"), or a family's task set
/// (set="metaworld/mt10", TaskFamily::task_sets; a set's name alone when one family has it).
struct TaskSelector {
  std::string name;  ///< as written
  bool set = false;  ///< written as set="..."
  int line = 0;      ///< in the experiment file, for errors
};

struct Experiment {
  std::string name;
  std::string file;
  std::vector<TaskSelector> tasks;
  std::vector<std::string> pipelines;  ///< names or paths as written
  std::vector<std::uint64_t> seeds;
  std::vector<ExperimentSet> sets;
  double unit_timeout_s = 0;           ///< 0: none
  /// The "SLOT.PARAM=VALUE" overrides that apply to the units of `task` ("family/task") and
  /// `pipeline`, in file order.
  std::vector<std::string> sets_for(const std::string& task, const std::string& pipeline) const;
};

struct Unit {
  int index = 0;  ///< position in the full, unsharded list
  std::string task, pipeline;
  std::uint64_t seed = 0;
  /// Folder of the unit below the batch folder: <family>-<task>/<pipeline>/seed-<seed>.
  std::filesystem::path folder() const;
};

/// Reads an experiment file; errors name the file, line and key (ConfigError).
Experiment load_experiment(const std::filesystem::path& file);

/// Expands task patterns and sets against the host's families ("metaworld/*" = every metaworld
/// task) and returns every unit in a fixed order: tasks, then pipelines, then seeds.
std::vector<Unit> expand_units(const Experiment& e, const PluginHost& host);

/// The units of shard k of n: unit i belongs to shard i mod n. "K/N" is parsed by parse_shard.
std::vector<Unit> shard_units(const std::vector<Unit>& units, int k, int n);
/// Parses "K/N" with 0 <= K < N; throws lwm::Error otherwise.
std::pair<int, int> parse_shard(const std::string& text);

/// True when the unit folder holds a complete result file (written atomically by `lwm run`). A
/// result whose learner failed is not complete: it has the planner's episodes but no policy.
bool unit_complete(const std::filesystem::path& unit_folder);
/// The first line of the learner's error when a parsed result file says its learning failed,
/// else "".
std::string learning_error(const nlohmann::json& result);
/// The same for the result file in a unit folder ("" when there is none or it does not parse).
std::string learning_error(const std::filesystem::path& unit_folder);

/// The identity of a unit as its folder's unit.json records it: the experiment, the unit and
/// the overrides it runs with (written by run_batch before the worker starts).
nlohmann::json unit_identity(const Experiment& experiment, const Unit& unit);

/// Refuses a batch folder that holds another experiment's work, before anything is written:
/// batch.json naming another experiment, a unit.json of another experiment anywhere below, or a
/// unit folder of `units` whose unit.json (or, for folders from before unit.json, result.json)
/// records another unit or other overrides. Throws lwm::Error listing what differs, so that
/// results of two experiments are never skipped as complete or merged into one report.
void check_batch_folder(const Experiment& experiment, const std::vector<Unit>& units,
                        const std::filesystem::path& batch_folder);

/// How a batch runs its units.
struct BatchOptions {
  std::filesystem::path out;                ///< batch folder; units go below it
  int jobs = 1;                             ///< worker processes at once
  std::filesystem::path lwm;                ///< the `lwm` executable the workers run
  std::vector<std::string> plugin_paths;    ///< passed on as --plugin-path
  std::string assets;                       ///< passed on as --assets when set
  bool tty = false;                         ///< progress bar (else plain periodic lines)
  bool record = false;                      ///< workers get --record (replays, lwm/replay.hpp)
};

/// What happened to one unit.
struct UnitOutcome {
  Unit unit;
  UnitStatus status = UnitStatus::done;
  std::string detail;  ///< exit code or signal, and the tail of the unit's stderr
  double wall_s = 0;
};

/// Runs the units not yet complete, `jobs` at a time (after check_batch_folder; it writes
/// batch.json and each unit's unit.json), each as `lwm run ... --out <unit folder>`.
/// A failed, crashed or timed-out unit gets a status.json with the tail of its stderr; the batch
/// goes on. Workers die with the batch (PR_SET_PDEATHSIG), so an interrupted batch loses at most
/// the units in flight; a rerun skips the complete ones.
std::vector<UnitOutcome> run_batch(const Experiment& experiment, const std::vector<Unit>& units,
                                   const BatchOptions& options);

/// One row of a batch report: a (task, pipeline) pair over its seeds.
struct ReportRow {
  std::string task, pipeline;
  int units = 0, failed_units = 0;  ///< seeds with a result; seeds that failed or crashed
  double success_mean = 0, success_std = 0;  ///< over seeds (sample std; 0 for one seed)
  double length_mean = 0, length_std = 0;
  double return_mean = 0, return_std = 0;
  long llm_calls = 0, cache_hits = 0, replans = 0;
  double wall_s = 0;  ///< summed over units
};

/// Reads every unit below a batch folder (result.json, or status.json for units that failed),
/// shards included, and aggregates them per (task, pipeline). A unit with a learner reports its
/// final evaluation; a planner-only unit its episodes.
std::vector<ReportRow> collect_report(const std::filesystem::path& batch_folder);
/// Writes report.md (the rows, then each pipeline's mean over tasks per family and over all) and
/// report.csv (the rows) into the folder; returns the Markdown.
std::string write_report(const std::filesystem::path& batch_folder, const std::vector<ReportRow>& rows);

}  // namespace lwm
