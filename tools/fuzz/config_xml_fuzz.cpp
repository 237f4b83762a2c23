// Fuzz target: the pipeline and experiment XML parsers (engine/src/pipeline.cpp, batch.cpp).
// The input is one file; load_pipeline and load_experiment both read it (the root element says
// which one accepts it). A file either loads or is refused with lwm::ConfigError; any other
// exception, a crash or a sanitizer report is a bug.
#include "fuzz_support.hpp"

#include <lwm/batch.hpp>
#include <lwm/pipeline.hpp>

#include <algorithm>
#include <cmath>

using namespace lwm;

namespace {

void check_pipeline(const std::filesystem::path& file) {
  PipelineConfig c;
  try {
    c = load_pipeline(file);
  } catch (const ConfigError&) {
    return;
  }
  for (const auto& [slot, st] : c.stages) {
    const auto& slots = stage_slots();
    fuzz::require(std::find(slots.begin(), slots.end(), slot) != slots.end(), "a stage in a known slot");
    fuzz::require(!st.plugin.empty(), "every stage names its plugin");
  }
  try {
    const RunConfig r = run_config_of(c);
    fuzz::require(r.episodes >= 1 && r.budget >= 0 && r.substate_steps >= 1 && r.gripper_steps >= 1 &&
                      r.max_replans >= 0,
                  "run parameters within range");
    fuzz::require(std::isfinite(r.advance_tolerance) && r.advance_tolerance >= 0 &&
                      std::isfinite(r.gripper_still) && r.gripper_still >= 0,
                  "run tolerances finite and >= 0");
  } catch (const ConfigError&) {
  }
}

void check_experiment(const std::filesystem::path& file) {
  Experiment e;
  try {
    e = load_experiment(file);
  } catch (const ConfigError&) {
    return;
  }
  fuzz::require(!e.tasks.empty() && !e.pipelines.empty() && !e.seeds.empty(),
                "an experiment has tasks, pipelines and seeds");
  fuzz::require(std::isfinite(e.unit_timeout_s) && e.unit_timeout_s >= 0, "a timeout finite and >= 0");
  for (const auto& s : e.sets)
    for (const auto& p : s.pipelines)
      fuzz::require(std::find(e.pipelines.begin(), e.pipelines.end(), p) != e.pipelines.end(),
                    "a <set pipeline> names one of the experiment's pipelines");
  (void)e.sets_for(e.tasks.front().name, e.pipelines.front());
  Unit u;
  u.task = e.tasks.front().name;
  u.pipeline = e.pipelines.front();
  u.seed = e.seeds.back();
  (void)u.folder();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = fuzz::scratch() / "input.xml";
  fuzz::write_input(file, data, size);
  check_pipeline(file);
  check_experiment(file);
  return 0;
}
