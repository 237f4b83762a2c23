// codespace/lua through the plugin host, for what its child processes guarantee
// (plugins/codespace/lua/lua_isolation.hpp): a program stuck inside one library call that no
// in-process check can interrupt is stopped with an error naming the time limit, never scored a
// success; every call starts from the compiled state; and every text a program makes (errors,
// prints, names in its result) reaches the feedback capped, marked where cut, and valid UTF-8.
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>
#include <lwm/text_limits.hpp>

#include "codespace_lua_support.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include <unistd.h>

namespace {

using namespace lwm::test;

// The stall of issue 29: table.insert on a table whose __len claims `length` entries and whose
// __index / __newindex lead through a chain of 1,990 plain tables (Lua allows 2,000). table.insert shifts every
// entry in C, each access walks the whole chain, and no Lua instruction runs meanwhile.
std::string stall(const std::string& length) {
  return "local head = {} local t = head\n"
         "for i = 1, 1990 do local nxt = {} setmetatable(t, {__index = nxt, __newindex = nxt}) t = nxt end\n"
         "local victim = setmetatable({}, {__len = function() return " + length + " end, "
         "__index = head, __newindex = head})\n"
         "table.insert(victim, 1, 0)\n";
}

/// Ends the test binary should a case hang (a generous bound: only there to keep CI moving).
struct Watchdog {
  Watchdog() { ::alarm(180); }
  ~Watchdog() { ::alarm(0); }
};

#define EXPECT_HAS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "expected \"" << (part) << "\" in:\n" << (text)

bool valid_utf8(const std::string& s) { return lwm::capped_text(s, s.size() + 64) == s; }

/// Calls the program on a bad state (goal x > 0); expects an error; returns its feedback after
/// checking that a good state still works.
std::string bad_call(const std::string& source, std::shared_ptr<lwm::CodeSpace> cs = codespace()) {
  lwm::CompileResult c = cs->compile(lua(source), task());
  EXPECT_TRUE(c.ok()) << c.feedback;
  if (!c.ok()) return c.feedback;
  const lwm::CallResult bad = c.fn->call(state(0.2));
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(bad.waypoints.empty());
  const lwm::CallResult good = c.fn->call(state(-0.2));
  EXPECT_TRUE(good.ok) << good.feedback;
  EXPECT_EQ(good.waypoints.size(), 2u);
  return bad.feedback;
}

}  // namespace

// --- limits that hold whatever the program does -----------------------------------------------

TEST(CodespaceLuaIsolation, AStallInsideALibraryCallIsKilledAtTheDeadline) {
  Watchdog w;
  // 2^24 - 1 entries: minutes of work in one C call, were the process not killed.
  const std::string fb = bad_call(sometimes(stall("(1 << 24) - 1")), codespace({{"timeout_s", "0.25"}}));
  EXPECT_HAS(fb, "generate_trajectory was stopped: time limit exceeded: the program ran longer "
                 "than 0.25 s");
  EXPECT_HAS(fb, "killed the process running it");
  EXPECT_HAS(fb, "(called as generate_trajectory(");
}

TEST(CodespaceLuaIsolation, AStallAtTopLevelFailsTheCompile) {
  Watchdog w;
  const std::string source = stall("(1 << 24) - 1") + sometimes("");
  lwm::CompileResult c = codespace({{"timeout_s", "0.25"}})->compile(lua(source), task());
  EXPECT_FALSE(c.ok());
  EXPECT_HAS(c.feedback, "the program's top-level code was stopped: time limit exceeded");
}

TEST(CodespaceLuaIsolation, ALongLibraryCallThatReturnsIsStillOverTheLimit) {
  Watchdog w;
  // 2^16 entries: seconds of work in one C call, after which the program returns at once. Whether
  // the kill comes first or the call returns first, the outcome is the time limit, not success.
  const std::string fb = bad_call(sometimes(stall("1 << 16")), codespace({{"timeout_s", "0.05"}}));
  EXPECT_HAS(fb, "time limit exceeded: the program ran longer than 0.05 s");
}

// --- every call starts from the compiled state ------------------------------------------------

TEST(CodespaceLuaIsolation, CallsStartFromTheCompiledState) {
  auto fn = codespace()->compile(lua(R"(
calls = 0
local cache = {}
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  calls = calls + 1                 -- a global set at top level
  leaked = (leaked or 0) + 1        -- a global created by a call
  cache[#cache + 1] = goal[1]       -- an upvalue table the calls fill
  local g = calls * 0.1 + (leaked - 1) * 0.01 + (#cache - 1) * 0.001
  return { {init_ee, init_obj, goal, g} }
end
)"), task()).fn;
  ASSERT_TRUE(fn);
  for (int i = 0; i < 4; ++i) {
    const lwm::CallResult r = fn->call(state(-0.1 - 0.01 * i));
    ASSERT_TRUE(r.ok) << r.feedback;
    EXPECT_DOUBLE_EQ(r.waypoints[0].gripper, 0.1) << "call " << i << " saw what an earlier call left";
  }
}

TEST(CodespaceLuaIsolation, AFailedCallLeavesNothingBehind) {
  // A call that trips a limit, or one that leaves a coroutine dying, has no effect on the next.
  auto fn = codespace()->compile(lua(R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  if goal[1] > 0 then
    broken = true
    dead = coroutine.create(function() while true do end end)
    coroutine.resume(dead)
  end
  return { {init_ee, init_obj, goal, (broken or dead) and 1 or 0} }
end
)"), task()).fn;
  ASSERT_TRUE(fn);
  const lwm::CallResult bad = fn->call(state(0.2));
  EXPECT_FALSE(bad.ok);
  EXPECT_HAS(bad.feedback, "instruction budget exceeded");
  const lwm::CallResult next = fn->call(state(-0.2));
  ASSERT_TRUE(next.ok) << next.feedback;
  EXPECT_EQ(next.waypoints[0].gripper, 0.0);
}

// --- texts from programs are capped -----------------------------------------------------------

TEST(CodespaceLuaIsolation, AHugeErrorIsCappedAndMarked) {
  const std::string fb = bad_call(sometimes("error(('xy'):rep(10 << 20))"));
  EXPECT_LE(fb.size(), lwm::kMaxFeedbackBytes);
  EXPECT_HAS(fb, "generate_trajectory raised an error: program:3: xyxyxy");
  EXPECT_HAS(fb, "more bytes truncated]");
  EXPECT_HAS(fb, "at program:3 in function 'generate_trajectory'");  // the traceback survives
  // The same at top level.
  lwm::CompileResult c = codespace()->compile(lua("error(('xy'):rep(10 << 20))\n" + sometimes("")), task());
  EXPECT_FALSE(c.ok());
  EXPECT_LE(c.feedback.size(), lwm::kMaxFeedbackBytes);
  EXPECT_HAS(c.feedback, "the program's top-level code raised an error: program:1: xyxy");
  EXPECT_HAS(c.feedback, "more bytes truncated]");
}

TEST(CodespaceLuaIsolation, HugePrintOutputIsCappedAndMarked) {
  const std::string fb = bad_call(sometimes(
      "for i = 1, 1000 do print(('p'):rep(10000)) end error('after the prints')"));
  EXPECT_LE(fb.size(), lwm::kMaxFeedbackBytes);
  EXPECT_HAS(fb, "after the prints");
  EXPECT_HAS(fb, "The program printed:\npppp");
  EXPECT_HAS(fb, "more bytes truncated]");
}

TEST(CodespaceLuaIsolation, HugeNamesInAResultAreCapped) {
  const std::string fb = bad_call(sometimes("return { [('k'):rep(1 << 20)] = 1 }"));
  EXPECT_LE(fb.size(), lwm::kMaxFeedbackBytes);
  EXPECT_HAS(fb, "named field 'kkkk");
  EXPECT_HAS(fb, "more bytes truncated]");
}

TEST(CodespaceLuaIsolation, AHugeSyntaxErrorIsCapped) {
  lwm::CompileResult c = codespace()->compile(
      lua("local s = 'unfinished " + std::string(200 * 1024, 'u') + "\n"), task());
  EXPECT_FALSE(c.ok());
  EXPECT_LE(c.feedback.size(), lwm::kMaxFeedbackBytes);
  EXPECT_HAS(c.feedback, "the program does not compile: program:1: unfinished string");
  EXPECT_HAS(c.feedback, "more bytes truncated]");
}

TEST(CodespaceLuaIsolation, TextsFromProgramsAreValidUtf8) {
  const std::string fb = bad_call(sometimes("print('p\\xff') error('bad \\xfe\\xff bytes, good \\u{e9}')"));
  EXPECT_TRUE(valid_utf8(fb)) << fb;
  EXPECT_HAS(fb, "bad ?? bytes, good \xc3\xa9");
  EXPECT_HAS(fb, "The program printed:\np?");
}
