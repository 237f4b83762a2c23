// world_model/openai's reply parser and chat-answer reader on hostile replies, compiled into this
// test (tests/CMakeLists.txt). Found by review while writing the fuzz targets of tools/fuzz: a
// reply could crash the whole run with a stack overflow (std::regex recursing once per character
// of a run of spaces; a JSON waypoint list nested a million levels deep), and a number such as
// 1e400 escaped parse_chat_answer as an exception other than the parse errors it catches.
#include "chat_protocol.hpp"
#include "reply_parser.hpp"

#include <gtest/gtest.h>

#include <string>

using lwm::openai::extract_direct;
using lwm::openai::extract_program;
using lwm::openai::parse_chat_answer;

namespace {

const std::string kSpaces(1000000, ' ');
const std::string kBody = "(init_obj, goal, init_ee, init_gripper)\n  return {}\nend\n";

bool finds_program(const std::string& reply) { return extract_program(reply, "stop").ok; }

}  // namespace

TEST(OpenaiReplyParser, AMillionSpacesAroundTheEntryPointIsNoStackOverflow) {
  EXPECT_TRUE(finds_program("function" + kSpaces + "generate_trajectory" + kSpaces + kBody));
  EXPECT_TRUE(finds_program("```lua\ngenerate_trajectory" + kSpaces + "=" + kSpaces + "function" +
                            kSpaces + kBody + "```\n"));
  const auto none = extract_program("```lua\nx =" + kSpaces + "1\n```\n", "stop");
  EXPECT_FALSE(none.ok);
  EXPECT_NE(none.error.find("none defines function generate_trajectory"), std::string::npos);
}

TEST(OpenaiReplyParser, TheEntryPointIsFoundInTheFormsOfLuaAndNowhereElse) {
  for (const std::string good : {"function generate_trajectory(", "local function generate_trajectory (",
                                 "x=1;function\tgenerate_trajectory(", "generate_trajectory = function(",
                                 "generate_trajectory=function (", "(generate_trajectory = function(a)"})
    EXPECT_TRUE(finds_program(good + kBody)) << good;
  for (const std::string bad : {"function M.generate_trajectory(", "function M:generate_trajectory(",
                                "function generate_trajectory_v2(", "functiongenerate_trajectory(",
                                "xfunction generate_trajectory(", "t.generate_trajectory = function(",
                                "generate_trajectory == function(", "my_generate_trajectory = function(",
                                "generate_trajectory = functional("})
    EXPECT_FALSE(finds_program(bad + kBody)) << bad;
  // A block in another language that names the function is the program (docs/llm.md).
  const auto python = extract_program("```python\ndef generate_trajectory(a):\n  pass\n```\n", "stop");
  EXPECT_TRUE(python.ok);
  EXPECT_EQ(python.language, "python");
  EXPECT_FALSE(extract_program("```python\ndef generate_trajectory_x(a):\n  pass\n```\n", "stop").ok);
}

TEST(OpenaiReplyParser, AWaypointListNestedAMillionLevelsDeepIsAnErrorNotACrash) {
  const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
  for (const std::string& reply : {deep, "Here:\n```json\n" + deep + "\n```\n", "\"" + deep}) {
    const auto e = extract_direct(reply, "stop");
    EXPECT_FALSE(e.ok);
    EXPECT_NE(e.error.find("nests deeper than 128 levels"), std::string::npos) << e.error.substr(0, 200);
  }
  // The format itself nests three levels (four with {"waypoints": ...}).
  const auto ok = extract_direct(R"({"waypoints": [[[0, 0.5, 0.25], [0, 0.5, 0.125], [0, 0.75, 0.25], 1]]})", "stop");
  ASSERT_TRUE(ok.ok) << ok.error;
  EXPECT_NE(ok.source.find("{{{0, 0.5, 0.25}, {0, 0.5, 0.125}, {0, 0.75, 0.25}, 1}}"), std::string::npos) << ok.source;
}

TEST(OpenaiChatAnswer, ANumberBeyondDoubleOrADeepBodyIsAClearError) {
  for (const std::string body : {"1e400", R"({"choices": [{"message": {"content": "x"}, "n": -1e999}]})"}) {
    const auto a = parse_chat_answer(body);
    EXPECT_FALSE(a.ok) << body;
    EXPECT_NE(a.error.find("not valid JSON"), std::string::npos) << a.error;
  }
  const std::string deep = R"({"choices": [{"message": {"content": "x"}}], "x": )" + std::string(1000000, '[') +
                           std::string(1000000, ']') + "}";
  const auto a = parse_chat_answer(deep);
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.error.find("nests JSON deeper than 128 levels"), std::string::npos) << a.error.substr(0, 200);
}
