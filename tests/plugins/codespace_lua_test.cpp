// codespace/lua through the plugin host: good programs, every kind of bad program (syntax,
// runtime, shape, numbers, bounds, count) and hostile ones (endless loops, unbounded allocation,
// os/io, bytecode). Hostile programs must end with an error naming the limit in under 2 s, and
// the sandbox must stay usable afterwards.
#include <lwm/error.hpp>
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>

#include "codespace_lua_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

namespace {

using namespace lwm::test;


// A pick-and-place style program: above the object, down, close, up, to the goal.
const char* const kGood = R"(
local function above(p, h) return {p[1], p[2], p[3] + h} end
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local wps = {}
  wps[#wps + 1] = {above(init_obj, 0.1), init_obj, goal, 0}
  wps[#wps + 1] = {above(init_obj, 0.0), init_obj, goal, 0}
  wps[#wps + 1] = {above(init_obj, 0.0), init_obj, goal, true}
  wps[#wps + 1] = {above(goal, 0.0), goal, goal, 1}
  return wps
end
)";

std::shared_ptr<lwm::TrajectoryFn> compiled(const std::string& source,
                                            std::shared_ptr<lwm::CodeSpace> cs = codespace()) {
  lwm::CompileResult r = cs->compile(lua(source), task());
  EXPECT_TRUE(r.ok()) << r.feedback;
  return r.fn;
}

std::string compile_error(const std::string& source,
                          std::shared_ptr<lwm::CodeSpace> cs = codespace()) {
  lwm::CompileResult r = cs->compile(lua(source), task());
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.feedback.empty());
  return r.feedback;
}

std::string call_error(const std::string& source, const lwm::State& s = state()) {
  auto fn = compiled(source);
  if (!fn) return "(did not compile)";
  lwm::CallResult r = fn->call(s);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.waypoints.empty());
  return r.feedback;
}

#define EXPECT_HAS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "expected \"" << (part) << "\" in:\n" << (text)

/// Runs a program that misbehaves on goal x > 0 on a bad state, then on a good one.
struct Contained {
  std::string feedback;
  bool good_after = false;
};
Contained contain(const std::string& bad, std::shared_ptr<lwm::CodeSpace> cs = codespace()) {
  Contained c;
  auto fn = compiled(sometimes(bad), cs);
  if (!fn) return c;
  lwm::CallResult r = fn->call(state(0.2));
  EXPECT_FALSE(r.ok);
  c.feedback = r.feedback;
  lwm::CallResult again = fn->call(state(-0.2));
  c.good_after = again.ok && again.waypoints.size() == 2;
  EXPECT_TRUE(again.ok) << again.feedback;
  return c;
}

}  // namespace

// --- good programs -----------------------------------------------------------------------------

TEST(CodespaceLua, GoodProgramReturnsWaypoints) {
  auto fn = compiled(kGood);
  ASSERT_TRUE(fn);
  lwm::CallResult r = fn->call(state());
  ASSERT_TRUE(r.ok) << r.feedback;
  ASSERT_EQ(r.waypoints.size(), 4u);
  EXPECT_TRUE(r.waypoints[0].ee.isApprox(lwm::Vec3(0.1, 0.7, 0.16)));
  EXPECT_TRUE(r.waypoints[0].obj.isApprox(state().obj));
  EXPECT_TRUE(r.waypoints[3].goal.isApprox(state().goal));
  EXPECT_EQ(r.waypoints[1].gripper, 0.0);
  EXPECT_EQ(r.waypoints[2].gripper, 1.0);  // true = closed
  EXPECT_EQ(r.waypoints[3].gripper, 1.0);
  // Called again with another initial state, it answers for that state.
  lwm::State other = state();
  other.obj = lwm::Vec3(-0.2, 0.5, 0.1);
  lwm::CallResult r2 = fn->call(other);
  ASSERT_TRUE(r2.ok) << r2.feedback;
  EXPECT_TRUE(r2.waypoints[1].ee.isApprox(other.obj));
}

TEST(CodespaceLua, RandomNumbersAreReproducible) {
  const char* src = R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local x = (math.random() - 0.5) * 0.2
  return { {{x, 0.6, 0.2}, init_obj, goal, math.random()} }
end
)";
  auto a = compiled(src), b = compiled(src);
  ASSERT_TRUE(a && b);
  lwm::CallResult a1 = a->call(state()), a2 = a->call(state()), b1 = b->call(state());
  ASSERT_TRUE(a1.ok && a2.ok && b1.ok) << a1.feedback;
  EXPECT_EQ(a1.waypoints[0].ee.x(), a2.waypoints[0].ee.x());  // reseeded before each call
  EXPECT_EQ(a1.waypoints[0].ee.x(), b1.waypoints[0].ee.x());  // and the same in every state
  auto c = compiled(src, codespace({{"seed", "7"}}));
  lwm::CallResult c1 = c->call(state());
  ASSERT_TRUE(c1.ok);
  EXPECT_NE(a1.waypoints[0].ee.x(), c1.waypoints[0].ee.x());
  EXPECT_HAS(compile_error("math.randomseed()\n" + std::string(src)),
             "math.randomseed needs an explicit seed in this sandbox");
}

// Lua's string hash is seeded per state, so its own pairs() order differs between runs; the
// sandbox's pairs() visits keys in a canonical order, identical in every state.
TEST(CodespaceLua, PairsOrderIsReproducible) {
  const char* src = R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local t = {zeta = 1, [2] = 'two', alpha = 2, [true] = 0, beta = 3, [-1.5] = 'x', [10] = 'ten'}
  for i = 1, 30 do t['key' .. i] = i end
  local order = {}
  for k, v in pairs(t) do
    order[#order + 1] = tostring(k)
    t.beta = nil  -- removing keys during a traversal is allowed
  end
  print(table.concat(order, ' '))
  error('done')
end
)";
  auto a = compiled(src), b = compiled(src);
  ASSERT_TRUE(a && b);
  const std::string fa = a->call(state()).feedback, fb = b->call(state()).feedback;
  EXPECT_EQ(fa, fb);
  EXPECT_HAS(fa, "The program printed:\n-1.5 2 10 alpha key1 key10 key11 ");
  EXPECT_HAS(fa, " key9 zeta true\n");
  EXPECT_EQ(fa.find("beta"), std::string::npos) << fa;
  // __pairs is still honoured.
  auto c = compiled(R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local proxy = setmetatable({}, {__pairs = function(t) return function(_, k) if not k then return 1, 0.5 end end, t, nil end})
  for k, v in pairs(proxy) do return { {init_ee, init_obj, goal, v} } end
end
)");
  lwm::CallResult r = c->call(state());
  ASSERT_TRUE(r.ok) << r.feedback;
  EXPECT_EQ(r.waypoints[0].gripper, 0.5);
}

TEST(CodespaceLua, CompiledProgramOutlivesItsCodeSpace) {
  std::shared_ptr<lwm::TrajectoryFn> fn;
  {
    auto cs = codespace();
    fn = compiled(kGood, cs);
  }
  ASSERT_TRUE(fn);
  EXPECT_TRUE(fn->call(state()).ok);
}

// --- bad programs ------------------------------------------------------------------------------

TEST(CodespaceLua, SyntaxErrorNamesTheLine) {
  const std::string fb = compile_error("function generate_trajectory()\n  local x = \n  return x +\nend\n");
  EXPECT_HAS(fb, "does not compile");
  EXPECT_HAS(fb, "program:3: unexpected symbol near 'return'");
}

TEST(CodespaceLua, MarkdownFencesGetAHint) {
  EXPECT_HAS(compile_error(std::string("```lua\n") + kGood + "```\n"), "markdown fences");
}

TEST(CodespaceLua, CallFeedbackNamesTheArguments) {
  EXPECT_HAS(call_error(sometimes("error('no')"), state(0.2)),
             "(called as generate_trajectory({0.1, 0.7, 0.06}, {0.2, 0.8, 0.2}, {0, 0.6, 0.2}, 0))");
}

TEST(CodespaceLua, RuntimeErrorAtTopLevel) {
  const std::string fb = compile_error("local a = nil\nlocal b = a.field\n");
  EXPECT_HAS(fb, "top-level code raised an error");
  EXPECT_HAS(fb, "program:2: attempt to index a nil value (local 'a')");
  EXPECT_HAS(fb, "at program:2 in the top-level code");
}

TEST(CodespaceLua, RuntimeErrorInCallHasTraceback) {
  const std::string fb = call_error(R"(
local function lift(p)
  return {p[1], p[2], p.z + 0.1}
end
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  return { {lift(init_obj), init_obj, goal, 0} }
end
)");
  EXPECT_HAS(fb, "generate_trajectory raised an error: program:3: attempt to perform arithmetic on a nil value (field 'z')");
  EXPECT_HAS(fb, "at program:3 in function 'lift'");
  EXPECT_HAS(fb, "at program:6 in function 'generate_trajectory'");
}

TEST(CodespaceLua, ErrorWithNonStringValue) {
  const std::string fb = call_error(sometimes("error({code = 3})"), state(0.2));
  EXPECT_HAS(fb, "error object is a table value");
}

TEST(CodespaceLua, PrintOutputGoesIntoFeedback) {
  const std::string fb = call_error(sometimes("print('goal is', goal[1], true) error('stop')"), state(0.2));
  EXPECT_HAS(fb, "program:3: stop");
  EXPECT_HAS(fb, "The program printed:\ngoal is\t0.2\ttrue\n");
}

TEST(CodespaceLua, MissingFunction) {
  EXPECT_HAS(compile_error("function generate_trajectroy() return {} end"),
             "does not define a global function generate_trajectory(init_obj, goal, init_ee, "
             "init_gripper) (generate_trajectory is nil)");
  EXPECT_HAS(compile_error("local function generate_trajectory() return {} end"), "not as a local");
  EXPECT_HAS(compile_error("generate_trajectory = {1, 2, 3}"), "(generate_trajectory is table)");
}

TEST(CodespaceLua, WrongLanguage) {
  lwm::Program p = lua("def generate_trajectory(): pass");
  p.language = "python";
  lwm::CompileResult r = codespace()->compile(p, task());
  EXPECT_FALSE(r.ok());
  EXPECT_HAS(r.feedback, "runs Lua 5.4, but the program is written in 'python'");
}

TEST(CodespaceLua, WrongShapes) {
  auto ret = [](const std::string& value) {
    return "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n  return " + value +
           "\nend\n";
  };
  EXPECT_HAS(call_error(ret("nil")), "returned nothing (nil)");
  EXPECT_HAS(call_error(ret("42")), "returned a number; it must return a list of waypoints");
  EXPECT_HAS(call_error(ret("{}")), "returned an empty list");
  EXPECT_HAS(call_error(ret("{ee = init_ee, obj = init_obj, goal = goal, gripper = 0}")),
             "returned a table with a named field");
  EXPECT_HAS(call_error(ret("{ {init_ee, init_obj, goal} }")),
             "waypoint 1 has 3 entries, expected exactly 4");
  EXPECT_HAS(call_error(ret("{ {init_ee, init_obj, goal, 0}, 5 }")),
             "waypoint 2 is a number, expected");
  EXPECT_HAS(call_error(ret("{ {{0, 0.6}, init_obj, goal, 0} }")),
             "waypoint 1: ee has 2 entries, expected exactly 3 {x, y, z}");
  EXPECT_HAS(call_error(ret("{ {{x = 0, y = 0.6, z = 0.2}, init_obj, goal, 0} }")),
             "waypoint 1: ee has a named field");
  EXPECT_HAS(call_error(ret("{ {init_ee, {0, '0.6', 0.2}, goal, 0} }")),
             "waypoint 1: obj y is a string, expected a number");
  EXPECT_HAS(call_error(ret("{ {init_ee, init_obj, goal, 'open'} }")),
             "waypoint 1: gripper is a string, expected a number in [0, 1] (0 open, 1 closed)");
  EXPECT_HAS(call_error(ret("{ {init_ee, init_obj, goal, -1} }")),
             "waypoint 1: gripper = -1 is outside [0, 1] (0 open, 1 closed)");
  EXPECT_HAS(call_error(ret("{ {init_ee, init_obj, goal, 0}, nil, {init_ee, init_obj, goal, 0} }")),
             "holes");
  // Every message also restates the expected format.
  EXPECT_HAS(call_error(ret("{ {init_ee, init_obj, goal} }")),
             "{ {ee_x, ee_y, ee_z}, {obj_x, obj_y, obj_z}, {goal_x, goal_y, goal_z}, gripper }");
}

TEST(CodespaceLua, NonFiniteNumbers) {
  const std::string fb = call_error(R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  return { {init_ee, init_obj, goal, 0},
           {{0/0, 0.6, 0.2}, init_obj, goal, 0},
           {init_ee, {0.1, math.huge, 0.1}, goal, 0},
           {init_ee, init_obj, goal, 0/0} }
end
)");
  EXPECT_HAS(fb, "(3 problems)");
  EXPECT_HAS(fb, "waypoint 2: ee x = nan is not a finite number");
  EXPECT_HAS(fb, "waypoint 3: obj y = inf is not a finite number");
  EXPECT_HAS(fb, "waypoint 4: gripper = nan is not a finite number");
}

TEST(CodespaceLua, OutOfWorkspace) {
  const std::string fb = call_error(R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  return { {init_ee, init_obj, goal, 0},
           {{0.0, 0.6, 0.3}, init_obj, goal, 0},
           {{0.0, 0.6, 0.72}, init_obj, goal, 0},
           {{0.0, 0.6, 0.505}, init_obj, goal, 0} }  -- inside the 1 cm tolerance
end
)");
  EXPECT_HAS(fb, "generate_trajectory returned an invalid trajectory:\n- waypoint 3: ee z = 0.72 is "
                 "outside the workspace [0.05, 0.5]\n");
  EXPECT_EQ(fb.find("waypoint 4"), std::string::npos) << fb;
}

TEST(CodespaceLua, TooManyWaypoints) {
  const char* src = R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local t = {}
  for i = 1, N do t[i] = {init_ee, init_obj, goal, 0} end
  return t
end
)";
  auto with_n = [&](int n) { return "N = " + std::to_string(n) + "\n" + src; };
  EXPECT_TRUE(compiled(with_n(1000))->call(state()).ok);
  EXPECT_HAS(call_error(with_n(1001)), "returned 1001 waypoints; at most 1000 are allowed (parameter max_waypoints)");
  auto fn = compiled(with_n(11), codespace({{"max_waypoints", "10"}}));
  EXPECT_HAS(fn->call(state()).feedback, "returned 11 waypoints; at most 10");
}

TEST(CodespaceLua, ManyProblemsAreCounted) {
  const std::string fb = call_error(R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local t = {}
  for i = 1, 20 do t[i] = {{2, 0.6, 0.2}, init_obj, goal, 0} end
  return t
end
)");
  EXPECT_HAS(fb, "(20 problems)");
  EXPECT_HAS(fb, "... and 14 more");
}

// --- hostile programs: every limit, each followed by a good call ---------------------------------

TEST(CodespaceLua, EndlessLoopHitsInstructionBudget) {
  Contained c = contain("while true do end");
  EXPECT_HAS(c.feedback, "generate_trajectory was stopped: instruction budget exceeded");
  EXPECT_HAS(c.feedback, "at program:3 in function 'generate_trajectory'");
  EXPECT_TRUE(c.good_after);
}

TEST(CodespaceLua, EndlessLoopHitsTimeLimit) {
  auto cs = codespace({{"instruction_budget", "1000000000000"}, {"timeout_s", "0.25"}});
  Contained c = contain("local x = 0 while true do x = x + 1 end", cs);
  EXPECT_HAS(c.feedback, "time limit exceeded: the program ran longer than 0.25 s");
  EXPECT_EQ(c.feedback.find("instruction budget"), std::string::npos) << "the clock stopped it, not the budget";
  EXPECT_TRUE(c.good_after);
}

TEST(CodespaceLua, PcallCannotSwallowALimit) {
  Contained c = contain(
      "while true do pcall(function() while true do end end) end");
  EXPECT_HAS(c.feedback, "instruction budget exceeded");
  EXPECT_TRUE(c.good_after);
  // A long wall-clock limit, so that the memory cap is what stops it even on a loaded machine.
  Contained m = contain(
      "while true do pcall(function() local t = {} while true do t[#t + 1] = string.rep('x', 4096) "
      "end end) end",
      codespace({{"timeout_s", "60"}}));
  EXPECT_HAS(m.feedback, "memory limit exceeded");
  EXPECT_TRUE(m.good_after);
}

// Lua runs a message handler, and the __close handlers of a dying coroutine, with hooks still
// disabled when the error came from the limit hook; none of these may escape the limits.
TEST(CodespaceLua, HandlersAndClosersCannotEscapeALimit) {
  const std::string closer =
      "local looping = setmetatable({}, {__close = function() while true do end end})\n";
  const char* cases[] = {
      "xpcall(function() while true do end end, function(m) while true do end end)",
      "coroutine.wrap(function() local c <close> = looping while true do end end)()",
      "coroutine.wrap(function() local c <close> = looping\n"
      "  table.sort({3, 2, 1}, function(a, b) while true do end end) end)()",
      "local co = coroutine.create(function() local c <close> = looping while true do end end)\n"
      "  coroutine.resume(co) coroutine.close(co) while true do end",
      "local ok = pcall(function() local c <close> = looping while true do end end) while true do end",
  };
  for (const char* bad : cases) {
    Contained c = contain(closer + bad);
    EXPECT_HAS(c.feedback, "instruction budget exceeded");
    EXPECT_TRUE(c.good_after) << bad;
  }
  // A coroutine killed in one call cannot be closed in the next: every call starts from the
  // compiled state (codespace_lua_isolation_test.cpp), so the second call kills its own again.
  auto fn = compiled("local looping = setmetatable({}, {__close = function() while true do end end})\n"
                     "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
                     "  if not dead then dead = coroutine.create(function() local c <close> = looping "
                     "while true do end end) coroutine.resume(dead) end\n"
                     "  local ok, err = coroutine.close(dead)\n"
                     "  return { {init_ee, init_obj, goal, ok and 1 or 0} }\n"
                     "end\n");
  ASSERT_TRUE(fn);
  for (int i = 0; i < 2; ++i) {
    lwm::CallResult r = fn->call(state());
    EXPECT_FALSE(r.ok);
    EXPECT_HAS(r.feedback, "instruction budget exceeded");
  }
  // Ordinary uses still behave as in Lua.
  lwm::CallResult normal = compiled(R"(
function generate_trajectory(init_obj, goal, init_ee, init_gripper)
  local gen = coroutine.wrap(function() for i = 1, 3 do coroutine.yield(i) end end)
  local a, b, c = gen(), gen(), gen()
  local ok, msg = xpcall(function() error('boom') end, function(m) return 'handled: ' .. m end)
  assert(not ok and msg:sub(1, 9) == 'handled: ', msg)
  local co = coroutine.create(function() coroutine.yield() end)
  coroutine.resume(co)
  assert(coroutine.close(co))
  return { {{a * 0.1, 0.6, 0.2}, init_obj, goal, (b + c) / 5} }
end
)")->call(state());
  ASSERT_TRUE(normal.ok) << normal.feedback;
  EXPECT_DOUBLE_EQ(normal.waypoints[0].ee.x(), 0.1);
  EXPECT_DOUBLE_EQ(normal.waypoints[0].gripper, 1.0);
  EXPECT_HAS(call_error(sometimes("coroutine.wrap(function() error('inner') end)()"), state(0.2)),
             "program:3: inner");
}

TEST(CodespaceLua, EndlessLoopInsideACoroutine) {
  Contained c = contain("coroutine.wrap(function() while true do end end)()");
  EXPECT_HAS(c.feedback, "instruction budget exceeded");
  EXPECT_TRUE(c.good_after);
}

TEST(CodespaceLua, EndlessLoopAtTopLevel) {
  auto cs = codespace();
  const std::string fb = compile_error("while true do end", cs);
  EXPECT_HAS(fb, "top-level code was stopped: instruction budget exceeded");
  EXPECT_TRUE(compiled(kGood, cs)->call(state()).ok);
}

TEST(CodespaceLua, ExpensiveInstructionsStillHitTheTimeLimit) {
  // Each comparison of two 24 MB strings is one VM instruction that takes milliseconds: the
  // instruction budget alone would let this run for minutes; the wall-clock limit stops it.
  Contained cmp = contain("local a = string.rep('aaaa', 6000000) local b = a .. 'b' "
                          "while true do local c = a < b end");
  EXPECT_HAS(cmp.feedback, "time limit exceeded");
  EXPECT_TRUE(cmp.good_after);
  Contained cat = contain("local a = string.rep('a', 16000000) while true do local c = a .. 'b' end");
  EXPECT_HAS(cat.feedback, "time limit exceeded");
  EXPECT_TRUE(cat.good_after);
}

TEST(CodespaceLua, UnboundedAllocationHitsMemoryCap) {
  // A long wall-clock limit, so that the memory cap is what stops these even on a loaded machine.
  auto cs = codespace({{"timeout_s", "60"}});
  Contained tables = contain("local t = {} while true do t[#t + 1] = {1, 2, 3} end", cs);
  EXPECT_HAS(tables.feedback, "memory limit exceeded: the program tried to use more than 64 MB "
                              "(parameter memory_mb)");
  EXPECT_TRUE(tables.good_after);
  Contained strings = contain("local t = {} local s = 'x' while true do s = s .. s t[#t + 1] = s end", cs);
  EXPECT_HAS(strings.feedback, "memory limit exceeded");
  EXPECT_TRUE(strings.good_after);
  Contained rep = contain("local s = string.rep('x', 1 << 24, 'yyyy')", cs);
  EXPECT_HAS(rep.feedback, "memory limit exceeded");
  EXPECT_TRUE(rep.good_after);
  auto small = codespace({{"memory_mb", "4"}, {"timeout_s", "60"}});
  Contained capped = contain("local t = {} for i = 1, 1e6 do t[i] = i end", small);
  EXPECT_HAS(capped.feedback, "more than 4 MB");
  EXPECT_TRUE(capped.good_after);
}

TEST(CodespaceLua, OsAndIoAreUnavailable) {
  const std::filesystem::path marker = std::filesystem::temp_directory_path() / "lwm-lua-pwned";
  std::filesystem::remove(marker);
  Contained os = contain("os.execute('touch " + marker.string() + "')");
  EXPECT_HAS(os.feedback, "program:3: 'os' is not available in this sandbox");
  EXPECT_TRUE(os.good_after);
  EXPECT_FALSE(std::filesystem::exists(marker));
  Contained io = contain("local f = io.open('/etc/passwd') print(f:read('a'))");
  EXPECT_HAS(io.feedback, "'io' is not available in this sandbox");
  EXPECT_TRUE(io.good_after);
  for (const char* name : {"require", "dofile", "loadfile", "package", "debug", "collectgarbage", "loadstring"}) {
    EXPECT_HAS(call_error(sometimes(std::string("local f = ") + name), state(0.2)),
               std::string("'") + name + "' is not available in this sandbox");
  }
  // Hiding is by allow-list, so _G and _ENV hold nothing more than the environment itself.
  lwm::CallResult listed = compiled(sometimes("for k in pairs(_G) do if k == 'io' or k == 'os' or "
                                              "k == 'load' then error(k) end end"))->call(state(0.2));
  EXPECT_TRUE(listed.ok) << listed.feedback;
}

TEST(CodespaceLua, BytecodeIsRejected) {
  // A binary chunk header built by hand: ESC "Lua", version 5.4, format 0, LUAC_DATA, sizes.
  const std::string header = std::string("\x1bLua\x54\x00\x19\x93\r\n\x1a\n\x04\x08\x08", 15);
  // Through a Program whose source is binary.
  lwm::CompileResult r = codespace()->compile(lua(header + "rest of a chunk"), task());
  EXPECT_FALSE(r.ok());
  EXPECT_HAS(r.feedback, "binary (precompiled) Lua chunks are rejected");
  // From inside the sandbox: no loading function exists, and string.dump is gone everywhere.
  Contained load = contain("local f = load(string.char(27) .. 'Lua' .. string.char(0x54, 0)) f()");
  EXPECT_HAS(load.feedback, "'load' is not available in this sandbox");
  EXPECT_TRUE(load.good_after);
  EXPECT_HAS(call_error(sometimes("return string.dump(print)"), state(0.2)),
             "attempt to call a nil value (field 'dump')");
  EXPECT_HAS(call_error(sometimes("return ('x').dump(print)"), state(0.2)),
             "attempt to call a nil value (field 'dump')");
  // The string metatable (whose __index is the real string table) is not handed out.
  EXPECT_HAS(call_error(sometimes("local mt = getmetatable('') error(type(mt) .. ':' .. tostring(mt))"),
                        state(0.2)),
             "string:string metatable is locked");
}

TEST(CodespaceLua, UninterruptibleLibraryCallsAreCapped) {
  EXPECT_HAS(call_error(sometimes("local s = string.rep('', 1 << 40)"), state(0.2)),
             "string.rep: 1099511627776 repetitions exceed the sandbox limit");
  EXPECT_HAS(call_error(sometimes("table.move({}, 1, math.maxinteger, 2)"), state(0.2)),
             "table.move: a range of more than");
  EXPECT_HAS(call_error(sometimes("table.insert(setmetatable({}, {__len = function() return 1 << 50 end}), 1, 0)"),
                        state(0.2)),
             "table.insert: a table of length 1125899906842624 exceeds the sandbox limit");
  EXPECT_HAS(call_error(sometimes("local a, b = ('aaaa'):find('a-a-a-b')"), state(0.2)),
             "string.find is not available in this sandbox");
  EXPECT_HAS(call_error(sometimes("setmetatable({}, {__gc = function() while true do end end})"),
                        state(0.2)),
             "__gc metamethods are not allowed");
}

TEST(CodespaceLua, ParametersAreValidated) {
  EXPECT_THROW(codespace({{"memory_mb", "0"}}), lwm::Error);
  EXPECT_THROW(codespace({{"timeout_s", "-1"}}), lwm::Error);
  EXPECT_THROW(codespace({{"max_waypoints", "0"}}), lwm::Error);
  EXPECT_THROW(codespace({{"memory_mbb", "8"}}), lwm::Error);
  const lwm::PluginInfo& info = lwm::test::lua_host().find("codespace", "lua");
  for (const char* p : {"memory_mb", "instruction_budget", "timeout_s", "max_waypoints",
                        "bounds_tolerance", "seed", "max_source_kb"}) {
    bool found = false;
    for (const auto& d : info.params) found = found || (d.name == p && !d.doc.empty());
    EXPECT_TRUE(found) << p;
  }
}

TEST(CodespaceLua, OversizedSourceIsRejected) {
  const std::string big = "-- " + std::string(300 * 1024, 'x') + "\n" + kGood;
  EXPECT_HAS(compile_error(big), "at most 262144 are accepted (parameter max_source_kb)");
}
