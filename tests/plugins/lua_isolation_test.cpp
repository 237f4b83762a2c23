// The child-process runner of codespace/lua (plugins/codespace/lua/lua_isolation.hpp), compiled
// into this test: every way a child can end comes back as its ChildEnd, the phase marks reset the
// deadline, the limits reach the child, forking works while other threads allocate, and the wire
// form of a CallResult survives a round trip and refuses malformed bytes. Nothing here asserts a
// duration: each case asserts how the child ended.
#include "lua_isolation.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include <unistd.h>

namespace {

using lwm::lua::ChildChannel;
using lwm::lua::ChildEnd;
using lwm::lua::ChildLimits;
using lwm::lua::ChildRun;
using lwm::lua::run_in_child;

/// Ends the test binary should a case hang (a generous bound: only there to keep CI moving).
struct Watchdog {
  Watchdog() { ::alarm(120); }
  ~Watchdog() { ::alarm(0); }
};

ChildLimits limits(double phase_s = 0.3) {
  ChildLimits l;
  l.phase_s = phase_s;
  l.cpu_s = 30;
  return l;
}

[[noreturn]] void hang() {
  for (;;) ::pause();
}

}  // namespace

TEST(LuaIsolation, AReportComesBack) {
  Watchdog w;
  const ChildRun run = run_in_child(limits(), [](ChildChannel& c) { c.report("hello"); });
  EXPECT_EQ(run.end, ChildEnd::reported);
  EXPECT_EQ(run.report, "hello");
}

TEST(LuaIsolation, AChildThatHangsAfterItsReportIsStillDone) {
  Watchdog w;
  const ChildRun run = run_in_child(limits(), [](ChildChannel& c) {
    c.report("done");
    hang();
  });
  EXPECT_EQ(run.end, ChildEnd::reported);
  EXPECT_EQ(run.report, "done");
}

TEST(LuaIsolation, AChildPastItsDeadlineIsKilled) {
  Watchdog w;
  const ChildRun run = run_in_child(limits(), [](ChildChannel&) { hang(); });
  EXPECT_EQ(run.end, ChildEnd::deadline);
  EXPECT_TRUE(run.report.empty());
}

TEST(LuaIsolation, EachPhaseHasItsOwnDeadline) {
  Watchdog w;
  // Three phases of 0.2 s each, under a deadline of 1 s per phase: done, with three marks.
  const ChildRun ok = run_in_child(limits(1.0), [](ChildChannel& c) {
    for (int i = 0; i < 3; ++i) {
      ::usleep(200000);
      c.next_phase();
    }
    c.report("three");
  });
  EXPECT_EQ(ok.end, ChildEnd::reported);
  EXPECT_EQ(ok.phases_done, 3);
  // A second phase that hangs is killed, and the parent knows which phase it was in.
  const ChildRun second = run_in_child(limits(), [](ChildChannel& c) {
    c.next_phase();
    hang();
  });
  EXPECT_EQ(second.end, ChildEnd::deadline);
  EXPECT_EQ(second.phases_done, 1);
}

TEST(LuaIsolation, ACrashIsReportedWithItsSignal) {
  Watchdog w;
  const ChildRun run = run_in_child(limits(), [](ChildChannel&) { std::raise(SIGSEGV); });
  EXPECT_EQ(run.end, ChildEnd::died);
  EXPECT_NE(run.detail.find("signal 11"), std::string::npos) << run.detail;
}

TEST(LuaIsolation, AnExitWithoutAReportIsReported) {
  Watchdog w;
  const ChildRun run = run_in_child(limits(), [](ChildChannel&) { ::_exit(3); });
  EXPECT_EQ(run.end, ChildEnd::died);
  EXPECT_NE(run.detail.find("exited with status 3"), std::string::npos) << run.detail;
  // An exception in the body never unwinds into the caller's frames in the child.
  const ChildRun thrown =
      run_in_child(limits(), [](ChildChannel&) { throw std::runtime_error("boom"); });
  EXPECT_EQ(thrown.end, ChildEnd::died);
  EXPECT_NE(thrown.detail.find("exited with status 1"), std::string::npos) << thrown.detail;
}

TEST(LuaIsolation, AnOversizedReportIsRefused) {
  Watchdog w;
  ChildLimits l = limits();
  l.max_report_bytes = 1000;
  const ChildRun run =
      run_in_child(l, [](ChildChannel& c) { c.report(std::string(5000, 'x')); });
  EXPECT_EQ(run.end, ChildEnd::bad_report);
  EXPECT_TRUE(run.report.empty());
  EXPECT_NE(run.detail.find("5000 bytes"), std::string::npos) << run.detail;
}

TEST(LuaIsolation, TheCpuLimitReachesTheChild) {
  Watchdog w;
  ChildLimits l = limits(60.0);  // the wall clock would wait a minute; the CPU limit ends it first
  l.cpu_s = 1;
  const ChildRun run = run_in_child(l, [](ChildChannel&) {
    volatile unsigned long x = 0;
    for (;;) x = x + 1;
  });
  EXPECT_EQ(run.end, ChildEnd::died);
  EXPECT_NE(run.detail.find("CPU time limit"), std::string::npos) << run.detail;
}

TEST(LuaIsolation, TheAddressSpaceLimitReachesTheChild) {
  Watchdog w;
  ChildLimits l = limits(10.0);
  l.extra_bytes = 64u << 20;
  const ChildRun run = run_in_child(l, [](ChildChannel& c) {
    void* p = std::malloc(std::size_t{1} << 30);  // 1 GB: beyond what the child may add
    c.report(p == nullptr ? "refused" : "granted");
  });
  EXPECT_EQ(run.end, ChildEnd::reported);
  EXPECT_EQ(run.report, "refused");
}

TEST(LuaIsolation, ChildrenOfAParentWhoseThreadsAllocate) {
  Watchdog w;
  std::atomic<bool> stop{false};
  std::vector<std::thread> busy;
  for (int t = 0; t < 2; ++t)
    busy.emplace_back([&stop] {
      std::vector<std::vector<char>> keep(64);
      for (unsigned i = 0; !stop.load(); ++i) keep[i % keep.size()].assign(1 + i % 5000, 'a');
    });
  int reported = 0;
  const int runs = 100;
  for (int i = 0; i < runs; ++i) {
    const ChildRun run = run_in_child(limits(10.0), [](ChildChannel& c) {
      std::vector<std::string> v;  // the child allocates too
      for (int k = 0; k < 100; ++k) v.emplace_back(1000 + k, 'b');
      c.report(std::to_string(v.size()));
    });
    reported += run.end == ChildEnd::reported && run.report == "100" ? 1 : 0;
  }
  stop = true;
  for (auto& t : busy) t.join();
  EXPECT_EQ(reported, runs);
}

TEST(LuaIsolation, CallResultsRoundTrip) {
  lwm::CallResult r;
  r.ok = true;
  r.feedback = std::string("text with \0 a zero byte", 23);
  for (int i = 0; i < 3; ++i) {
    lwm::Waypoint w;
    w.ee = lwm::Vec3(i, 0.5, -1e-300);
    w.obj = lwm::Vec3(1, 2, 3);
    w.goal = lwm::Vec3(-0.0, 7, 8);
    w.gripper = 0.25 * i;
    r.waypoints.push_back(w);
  }
  const std::string bytes = lwm::lua::encode_call_result(r);
  lwm::CallResult back;
  ASSERT_TRUE(lwm::lua::decode_call_result(bytes, 10, back));
  EXPECT_TRUE(back.ok);
  EXPECT_EQ(back.feedback, r.feedback);
  ASSERT_EQ(back.waypoints.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.waypoints[i].ee, r.waypoints[i].ee);
    EXPECT_EQ(back.waypoints[i].goal, r.waypoints[i].goal);
    EXPECT_EQ(back.waypoints[i].gripper, r.waypoints[i].gripper);
  }
  // More waypoints than allowed, a cut, a stray byte, a bad flag: all refused.
  EXPECT_FALSE(lwm::lua::decode_call_result(bytes, 2, back));
  EXPECT_FALSE(lwm::lua::decode_call_result(bytes.substr(0, bytes.size() - 1), 10, back));
  EXPECT_FALSE(lwm::lua::decode_call_result(bytes + "x", 10, back));
  EXPECT_FALSE(lwm::lua::decode_call_result("\2" + bytes.substr(1), 10, back));
  EXPECT_FALSE(lwm::lua::decode_call_result("", 10, back));
  EXPECT_FALSE(lwm::lua::decode_call_result(std::string("\0\xff\xff\xff\xff", 5), 10, back));
}
