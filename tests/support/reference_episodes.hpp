#pragma once
// Episodes of the `lwm` pipeline with a task's shipped program, checked step by step as the
// Meta-World task tests check them.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "support/plugins.hpp"

namespace lwm_test {

/// Runs `episodes` episodes (run seed 11) of the reference program on `task` and checks every
/// step: no physics fault, a reward in [0, 10], the task's success flag equal to `rule(rec, t)`
/// for step t; and that no episode starts in success. `done(rec)` checks each successful
/// episode. Returns how many succeeded.
inline int check_reference_episodes(lwm::Task& task, int episodes,
                                    const std::function<bool(const Recorder&, std::size_t)>& rule,
                                    const std::function<void(const Recorder&)>& done) {
  Recorder rec(task);
  lwm::RunConfig run;
  run.seed = 11;
  lwm::EpisodeRunner runner(rec, reference_stages(), run);
  const lwm::ProgramRecord& program = runner.prepare();
  EXPECT_TRUE(program.ok) << program.error;
  if (!program.ok) return 0;
  int successes = 0;
  for (int ep = 0; ep < episodes; ++ep) {
    SCOPED_TRACE("episode " + std::to_string(ep));
    const lwm::EpisodeRecord e = runner.run_episode(ep);
    EXPECT_FALSE(rec.steps.empty()) << e.status << ": " << e.feedback;
    if (rec.steps.empty()) continue;
    for (std::size_t t = 0; t < rec.steps.size(); ++t) {
      const lwm::StepResult& r = rec.steps[t];
      EXPECT_FALSE(r.physics_fault) << "step " << t;
      EXPECT_EQ(r.success, rule(rec, t)) << "step " << t;
      EXPECT_GE(r.reward, 0.0) << "step " << t;
      EXPECT_LE(r.reward, 10.0) << "step " << t;
      if (::testing::Test::HasFailure()) return successes;  // one step's report is enough
    }
    EXPECT_FALSE(rec.steps.front().success);
    if (!e.success) continue;
    ++successes;
    done(rec);
  }
  return successes;
}

}  // namespace lwm_test
