// lwm/atomic_file.hpp under faults (issue 29): a write past a file-size limit (how a full disk
// looks to the writer), a writer killed mid-write and a writer killed by SIGKILL at an arbitrary
// moment each leave the target absent or whole, never half a file; sealed files refuse truncation
// and damage.
#include <lwm/atomic_file.hpp>
#include <lwm/error.hpp>

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const lwm_test::TempDir& root() {
  static lwm_test::TempDir d("lwm-atomic-file");
  return d;
}

fs::path fresh(const std::string& name) {
  const fs::path d = root().path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

/// In a child process: limits file sizes to `limit` bytes, sets SIGXFSZ's action, runs `body` and
/// exits with its result. Returns the wait status.
template <class Body>
int in_child(rlim_t limit, void (*on_xfsz)(int), Body body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    rlimit r{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &r);
    std::signal(SIGXFSZ, on_xfsz);
    ::_exit(body());
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

/// Version k of a file: 1 MB of one letter, then a line naming k.
std::string version(int k) {
  return std::string(1 << 20, static_cast<char>('a' + k % 26)) + "\nversion " + std::to_string(k) + "\n";
}

bool is_whole_version(const std::string& text) {
  if (text.size() < (1u << 20) || text.find('\n') != (1u << 20)) return false;
  const int k = std::stoi(text.substr(text.rfind(' ') + 1));
  return text == version(k);
}

}  // namespace

TEST(AtomicFile, WritesReplaceTheFileWholeAndCreateTheFolder) {
  const fs::path f = fresh("basic") / "sub" / "result.json";
  lwm::write_file_atomically(f, "first\n");
  EXPECT_EQ(slurp(f), "first\n");
  lwm::write_file_atomically(f, "second, longer\n");
  EXPECT_EQ(slurp(f), "second, longer\n");
  EXPECT_EQ(entries(f.parent_path()), 1u);  // no temporary left
}

TEST(AtomicFile, AWriteOverAFileSizeLimitIsAClearErrorAndLeavesThePreviousFile) {
  // RLIMIT_FSIZE makes write() fail as a full disk does (EFBIG here, ENOSPC there), without root.
  const fs::path dir = fresh("limit");
  const fs::path f = dir / "result.json";
  lwm::write_file_atomically(f, "the previous result\n");
  const int status = in_child(64 * 1024, SIG_IGN, [&] {
    try {
      lwm::write_file_atomically(f, version(1));
      return 2;  // no error
    } catch (const lwm::Error& e) {
      const std::string m = e.what();
      const bool clear = m.find("cannot write " + f.string()) != std::string::npos &&
                         m.find("File too large") != std::string::npos &&
                         m.find("the previous version") != std::string::npos;
      return clear ? 0 : 3;
    }
  });
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: no error; 3: the message lacks the file or the reason";
  EXPECT_EQ(slurp(f), "the previous result\n");
  EXPECT_EQ(entries(dir), 1u) << "the failed write left its temporary";
}

TEST(AtomicFile, AWriterKilledMidWriteLeavesThePreviousFileAndTheNextWriteSweepsItsTemporary) {
  // SIGXFSZ's default action kills the writer inside write(), half way through the temporary.
  const fs::path dir = fresh("killed");
  const fs::path f = dir / "checkpoint.pt";
  lwm::write_file_atomically(f, "the previous checkpoint\n");
  const int status = in_child(64 * 1024, SIG_DFL, [&] {
    lwm::write_file_atomically(f, version(2));
    return 0;
  });
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGXFSZ);
  EXPECT_EQ(slurp(f), "the previous checkpoint\n");
  ASSERT_EQ(entries(dir), 2u);  // the file and the dead writer's temporary, which nobody reads
  lwm::write_file_atomically(f, "the next checkpoint\n");
  EXPECT_EQ(slurp(f), "the next checkpoint\n");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, SigkillAtAnArbitraryMomentLeavesOneWholeVersion) {
  const fs::path dir = fresh("sigkill");
  const fs::path f = dir / "result.json";
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(ready[0]);
    for (int k = 0;; ++k) {
      lwm::write_file_atomically(f, version(k));
      if (k == 1) (void)!::write(ready[1], "x", 1);  // two versions written: kill me when you like
    }
  }
  ::close(ready[1]);
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(ready[0]);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_TRUE(is_whole_version(slurp(f))) << "a reader saw a partial file";
  EXPECT_LE(entries(dir), 2u);
}

TEST(AtomicFile, AFolderThatCannotBeMadeIsAClearError) {
  const fs::path dir = fresh("blocked");
  std::ofstream(dir / "plain") << "a file where a folder should be";
  try {
    lwm::write_file_atomically(dir / "plain" / "result.json", "x");
    ADD_FAILURE() << "no error";
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + (dir / "plain" / "result.json").string()),
              std::string::npos)
        << e.what();
  }
}

TEST(AtomicFile, ASealedFileRefusesTruncationDamageAndAnotherKind) {
  const fs::path dir = fresh("sealed");
  const fs::path f = dir / "state.bin";
  const std::string payload = std::string("binary\0payload", 14) + version(3);
  lwm::write_file_atomically(f, lwm::seal(payload, "kind-1"));
  EXPECT_TRUE(lwm::unseal(f, "kind-1") == payload);
  const std::string sealed = slurp(f);
  auto refused = [&](const std::string& bytes, const std::string& kind, const std::string& words) {
    std::ofstream(f, std::ios::binary | std::ios::trunc) << bytes;
    try {
      lwm::unseal(f, kind);
      ADD_FAILURE() << "accepted: " << words;
    } catch (const lwm::Error& e) {
      EXPECT_NE(std::string(e.what()).find(f.string() + " " + words), std::string::npos) << e.what();
    }
  };
  refused(sealed.substr(0, sealed.size() - 1), "kind-1", "is truncated");
  std::string flipped = sealed;
  flipped[sealed.size() / 2] = static_cast<char>(flipped[sealed.size() / 2] ^ 1);
  refused(flipped, "kind-1", "is corrupted");
  refused(sealed + "x", "kind-1", "is corrupted");
  refused(sealed, "kind-2", "is not a kind-2 file");
  refused("", "kind-1", "is not a kind-1 file (it is empty)");
  refused(sealed.substr(0, 20), "kind-1", "is not a kind-1 file");
  EXPECT_THROW(lwm::unseal(dir / "absent", "kind-1"), lwm::Error);
}
