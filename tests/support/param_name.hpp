#pragma once
// Readable names for parametrised tests. ctest shows each case as
// "<suite>/<test>/<name>  # GetParam() = <printed parameter>": ParamName makes <name> from the
// parameter, and a PrintTo(const Case&, std::ostream*) beside the parameter's struct prints it as
// text instead of GoogleTest's byte dump.
//
//   void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }
//   INSTANTIATE_TEST_SUITE_P(AllTasks, Suite, ::testing::ValuesIn(cases()), lwm_test::ParamName());
#include <gtest/gtest.h>

#include <cctype>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>

namespace lwm_test {

/// `text` as a test name: letters and digits kept, anything else an underscore
/// ("metaworld/reach-wall" -> "metaworld_reach_wall").
inline std::string test_name(std::string_view text) {
  std::string n(text);
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

/// Name generator: a string parameter's text, or what the parameter's PrintTo prints.
struct ParamName {
  template <class P>
  std::string operator()(const ::testing::TestParamInfo<P>& info) const {
    if constexpr (std::is_convertible_v<const P&, std::string_view>) {
      return test_name(info.param);
    } else {
      std::ostringstream printed;
      PrintTo(info.param, &printed);
      return test_name(printed.str());
    }
  }
};

}  // namespace lwm_test
