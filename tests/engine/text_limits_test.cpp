// capped_text() (engine/include/lwm/text_limits.hpp): texts that fit come back unchanged, longer
// ones keep their head, end with a marker that counts what was cut and never exceed the cap; the
// result is valid UTF-8 whatever the input, with multi-byte characters never split.
#include <lwm/text_limits.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

bool is_clean(const std::string& s) { return lwm::capped_text(s, s.size() + 64) == s; }

}  // namespace

TEST(TextLimits, ATextThatFitsIsUnchanged) {
  EXPECT_EQ(lwm::capped_text("", 10), "");
  EXPECT_EQ(lwm::capped_text("hello", 5), "hello");
  EXPECT_EQ(lwm::capped_text("h\xc3\xa9llo \xe2\x82\xac \xf0\x9f\x98\x80", 64),
            "h\xc3\xa9llo \xe2\x82\xac \xf0\x9f\x98\x80");
}

TEST(TextLimits, ALongTextKeepsItsHeadAndSaysHowMuchWasCut) {
  const std::string text(100000, 'x');
  const std::string out = lwm::capped_text(text, 1000);
  EXPECT_LE(out.size(), 1000u);
  EXPECT_EQ(out.substr(0, 900), std::string(900, 'x'));
  const std::size_t kept = out.find(' ');
  ASSERT_NE(kept, std::string::npos);
  EXPECT_EQ(out.substr(kept), lwm::truncation_marker(100000 - kept));
  EXPECT_NE(out.find("more bytes truncated]"), std::string::npos);
}

TEST(TextLimits, TheCutNeverSplitsACharacter) {
  // Three-byte characters: whatever the cap, what is kept before the marker is whole characters.
  std::string euros;
  for (int i = 0; i < 400; ++i) euros += "\xe2\x82\xac";
  for (std::size_t cap = 40; cap < 80; ++cap) {
    const std::string out = lwm::capped_text(euros, cap);
    EXPECT_LE(out.size(), cap);
    EXPECT_TRUE(is_clean(out)) << cap;
    EXPECT_EQ(out.find(" [...") % 3, 0u) << cap;
  }
}

TEST(TextLimits, InvalidBytesBecomeQuestionMarks) {
  EXPECT_EQ(lwm::capped_text("a\xff" "b\xc3" "c\xed\xa0\x80" "d\xc0\xaf", 100), "a?b?c???d??");
  EXPECT_EQ(lwm::capped_text("cut \xe2\x82", 100), "cut ??");  // a character cut short
  EXPECT_EQ(lwm::capped_text(std::string("nul\0byte", 8), 100), std::string("nul\0byte", 8));
  std::string junk;
  for (int i = 0; i < 5000; ++i) junk += static_cast<char>(0x80 + i % 128);
  const std::string out = lwm::capped_text(junk, 300);
  EXPECT_LE(out.size(), 300u);
  EXPECT_TRUE(is_clean(out));
}

TEST(TextLimits, ACapBelowTheMarkerGivesTheMarker) {
  EXPECT_EQ(lwm::capped_text("abcdefghijklmnop", 3), lwm::truncation_marker(16));
  std::string s = "in place, too long";
  lwm::cap_text(s, 0);
  EXPECT_EQ(s, lwm::truncation_marker(18));
}
