// lwm report's aggregation: seeds of one (task, pipeline) merged into mean ± sample std, a
// learning unit reported by its last evaluation, the replanner's LLM calls and cache hits added to
// the first program's, failed units counted (a failed learner too), and a failed unit that a rerun
// completed not counted; the Markdown's means over tasks per family.
#include <lwm/batch.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"

#include <cmath>
#include <fstream>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void write(const fs::path& file, const json& j) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << j.dump();
}

json planner_result(const std::string& task, double success, double length, int llm_calls, int replan_calls,
                    int replan_hits) {
  return {{"unit", {{"task", task}, {"pipeline", "lwm"}}},
          {"program", {{"llm_calls", llm_calls}, {"cache_hits", 0}}},
          {"summary",
           {{"success_rate", success},
            {"mean_length", length},
            {"mean_return", 10 * success},
            {"replans", 2},
            {"replan_llm_calls", replan_calls},
            {"replan_cache_hits", replan_hits}}},
          {"wall_s", 1.5}};
}

}  // namespace

TEST(BatchReport, MergesSeedsAddsReplannerCallsAndReportsLearnersByTheirLastEvaluation) {
  const fs::path dir = lwm_test::scratch_dir("batch-report", "r");
  write(dir / "a/lwm/seed-0/result.json", planner_result("metaworld/reach", 1.0, 20, 1, 3, 1));
  write(dir / "a/lwm/seed-1/result.json", planner_result("metaworld/reach", 0.5, 40, 1, 0, 0));
  json learner = planner_result("metaworld/reach", 0.0, 500, 0, 0, 0);  // its planner episodes
  learner["unit"]["pipeline"] = "lwm-dpo";
  learner["learning"] = {{"curve", json::array({{{"success_rate", 0.2}, {"mean_length", 300}, {"mean_return", 1}},
                                                {{"success_rate", 0.9}, {"mean_length", 30}, {"mean_return", 9}}})}};
  write(dir / "a/lwm-dpo/seed-0/result.json", learner);
  write(dir / "a/lwm-dpo/seed-1/status.json", {{"task", "metaworld/reach"}, {"pipeline", "config/pipelines/lwm-dpo.xml"}});
  // A learner that failed leaves a result file with the planner's episodes (100 % here) and its
  // error: the unit failed, and its planner episodes are not the learner's result.
  json broken = planner_result("metaworld/reach", 1.0, 25, 0, 0, 0);
  broken["unit"]["pipeline"] = "lwm-dpo";
  broken["format"] = "lwm-result-1";
  broken["learning"] = {{"ok", false}, {"error", "learner/sac_dpo: sizes differ\nframe #0 ..."}, {"curve", json::array()}};
  write(dir / "a/lwm-dpo/seed-2/result.json", broken);
  EXPECT_FALSE(lwm::unit_complete(dir / "a/lwm-dpo/seed-2"));  // a rerun redoes it
  EXPECT_EQ(lwm::learning_error(dir / "a/lwm-dpo/seed-2"), "learner/sac_dpo: sizes differ");
  EXPECT_EQ(lwm::learning_error(dir / "a/lwm-dpo/seed-0"), "");
  // A unit that failed once and was completed by a rerun counts as complete, not failed.
  write(dir / "a/lwm/seed-2/status.json", {{"task", "metaworld/reach"}, {"pipeline", "lwm"}});
  write(dir / "a/lwm/seed-2/result.json", planner_result("metaworld/reach", 0.75, 30, 1, 0, 0));

  const std::vector<lwm::ReportRow> rows = lwm::collect_report(dir);
  ASSERT_EQ(rows.size(), 2u);
  const lwm::ReportRow& planner = rows[0].pipeline == "lwm" ? rows[0] : rows[1];
  const lwm::ReportRow& dpo = rows[0].pipeline == "lwm" ? rows[1] : rows[0];
  EXPECT_EQ(planner.units, 3);
  EXPECT_EQ(planner.failed_units, 0);
  EXPECT_DOUBLE_EQ(planner.success_mean, 0.75);
  EXPECT_DOUBLE_EQ(planner.success_std, 0.25);  // sample std of 1, 0.5, 0.75
  EXPECT_DOUBLE_EQ(planner.length_mean, 30);
  EXPECT_EQ(planner.llm_calls, 3 + 3);  // three first programs, three replanner calls
  EXPECT_EQ(planner.cache_hits, 1);
  EXPECT_EQ(planner.replans, 6);
  EXPECT_DOUBLE_EQ(planner.wall_s, 4.5);

  EXPECT_EQ(dpo.units, 1);
  EXPECT_EQ(dpo.failed_units, 2);
  EXPECT_DOUBLE_EQ(dpo.success_mean, 0.9);  // the last evaluation, not the planner's episodes
  EXPECT_DOUBLE_EQ(dpo.length_mean, 30);

  // A second task: the means over tasks weigh each task's mean the same.
  write(dir / "b/lwm/seed-0/result.json", planner_result("metaworld/push", 0.25, 50, 1, 0, 0));
  write(dir / "c/lwm/seed-0/result.json", planner_result("maze/paper", 1.0, 10, 1, 0, 0));
  const std::string md = lwm::write_report(dir, lwm::collect_report(dir));
  EXPECT_NE(md.find("| metaworld/reach | lwm | 3 | 75.0 ± 25.0 %"), std::string::npos) << md;
  EXPECT_NE(md.find("| metaworld | lwm | 2 | 50.0 % | 40.0 |"), std::string::npos) << md;  // (75 + 25) / 2
  EXPECT_NE(md.find("| all | lwm | 3 | 66.7 % | 30.0 |"), std::string::npos) << md;        // (75 + 25 + 100) / 3
  EXPECT_NE(md.find("| metaworld | lwm-dpo | 1 | 90.0 % | 30.0 |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(dir / "report.csv"));
}
