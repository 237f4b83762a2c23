// learner/sac_dpo's checkpoints under faults (issue 29): resuming from a checkpoint that is
// truncated, damaged or not a checkpoint at all is a clear error naming the file, and writes no
// policy. Checkpoints are written by lwm::write_file_atomically, whose faults (a kill mid-write, a
// full disk) tests/engine/atomic_file_test.cpp covers.
#include "learner_support.hpp"
#include "point_task.hpp"
#include "sac_learner.hpp"

#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace fs = std::filesystem;
using namespace lwm::sac;
using namespace lwm::sac::testing;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A run of `o` into `dir` stopped after its first checkpoint; returns the checkpoint's bytes.
std::string stopped_run(const LearnerOptions& o, const fs::path& dir) {
  lwm::test::PointTask task, demo_task;
  lwm::LearnRequest r = request(task, demo_task.demonstrations(3, 100), dir);
  const long stop_at = r.used + 100;  // the first checkpoint is at learner step 70
  r.progress = [&](long steps, long, const std::string&) {
    if (steps >= stop_at) throw Stop();
  };
  EXPECT_THROW(learn(o, r), Stop);
  return slurp(dir / kCheckpointFile);
}

}  // namespace

TEST(CheckpointFaults, ResumingFromADamagedCheckpointIsAClearErrorAndWritesNoPolicy) {
  const LearnerOptions o = small("dpo");
  const fs::path dir = fresh_dir("damaged");
  const std::string good = stopped_run(o, dir);
  ASSERT_GT(good.size(), 1000u);
  std::string flipped = good;
  for (std::size_t i = good.size() / 3; i < good.size() / 3 + 64; ++i) flipped[i] = static_cast<char>(~flipped[i]);
  const std::vector<std::pair<std::string, std::string>> damages = {
      {"truncated to half", good.substr(0, good.size() / 2)},
      {"truncated to nothing", ""},
      {"64 bytes flipped in the middle (torch's reader alone loads these)", flipped},
      {"one byte short", good.substr(0, good.size() - 1)},
      {"not an archive", "{\"format\": \"lwm-result-1\"}\n"}};
  for (const auto& [what, bytes] : damages) {
    std::ofstream(dir / kCheckpointFile, std::ios::binary | std::ios::trunc) << bytes;
    fs::remove(dir / kPolicyFile);
    lwm::test::PointTask task, demo_task;
    lwm::LearnRequest again = request(task, demo_task.demonstrations(3, 100), dir);
    again.resume = true;
    try {
      learn(o, again);
      ADD_FAILURE() << what << ": resumed without an error";
    } catch (const lwm::Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("cannot resume from " + (dir / kCheckpointFile).string()), std::string::npos) << what << ": " << m;
      EXPECT_NE(m.find("truncated or corrupted"), std::string::npos) << what << ": " << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << what << ": one line, no backtrace: " << m;
    }
    EXPECT_FALSE(fs::exists(dir / kPolicyFile)) << what;
    EXPECT_TRUE(slurp(dir / kCheckpointFile) == bytes) << what << ": the checkpoint is left for the user to inspect";
  }
  // The undamaged checkpoint still resumes.
  std::ofstream(dir / kCheckpointFile, std::ios::binary | std::ios::trunc) << good;
  lwm::test::PointTask task, demo_task;
  lwm::LearnRequest again = request(task, demo_task.demonstrations(3, 100), dir);
  again.resume = true;
  EXPECT_TRUE(learn(o, again).ok);
  fs::remove_all(dir);
}
