// lwm::ParamRange's syntax and checks, and lwm::ParamTable: one table giving the manifest's
// specs, parsing with range checks, defaults and the fingerprint (lwm/param_table.hpp).
#include <lwm/param_table.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

using lwm::ParamRange;

std::string problem(const std::string& range, const std::string& type, const std::string& value) {
  return ParamRange::parse(range, type).problem(value);
}

std::string syntax_error(const std::string& range, const std::string& type) {
  try {
    ParamRange::parse(range, type);
  } catch (const lwm::Error& e) {
    return e.what();
  }
  return "(no error)";
}

struct Part {
  double step;
};

struct Options {
  std::string mode;
  int count;
  long big;
  double ratio;
  bool on;
  int threads;
  Part part;
};

const lwm::ParamTable<Part>& part_table() {
  static const lwm::ParamTable<Part> t = lwm::ParamTable<Part>().add("step", &Part::step, "0.01", "(0, 1]", "a step");
  return t;
}

const lwm::ParamTable<Options>& table() {
  using O = Options;
  static const lwm::ParamTable<Options> t = lwm::ParamTable<Options>()
                                                .add("mode", &O::mode, "fast", "fast|slow", "a choice")
                                                .add("count", &O::count, "3", "[1, 10]", "an int")
                                                .add("big", &O::big, "-1", "[-1, inf)", "a long")
                                                .add("ratio", &O::ratio, "0.1", "[0, 1)", "a fraction")
                                                .add("on", &O::on, "true", "", "a switch")
                                                .add("threads", &O::threads, "1", "[1, 64]", "no result", false)
                                                .include(part_table(), &O::part);
  return t;
}

lwm::Params with(std::map<std::string, std::string> changes) {
  std::map<std::string, std::string> v;
  for (const auto& s : table().specs()) v[s.name] = s.default_value;
  for (const auto& [k, x] : changes) v[k] = x;
  return lwm::Params(v);
}

std::string parse_error(std::map<std::string, std::string> changes) {
  try {
    table().parse(with(std::move(changes)));
  } catch (const lwm::ParamError& e) {
    return e.key + ": " + e.problem;
  }
  return "(no error)";
}

}  // namespace

TEST(ParamRange, IntervalsHaveOpenAndClosedEndsAndInfiniteBounds) {
  EXPECT_EQ(problem("[0, 1]", "double", "0"), "");
  EXPECT_EQ(problem("[0, 1]", "double", "1"), "");
  EXPECT_EQ(problem("(0, 1]", "double", "0"), "0 is outside (0, 1]");
  EXPECT_EQ(problem("[0, 1)", "double", "1"), "1 is outside [0, 1)");
  EXPECT_EQ(problem("(0, inf)", "double", "1e300"), "");
  EXPECT_EQ(problem("(0, inf)", "double", "-0.01"), "-0.01 is outside (0, inf)");
  EXPECT_EQ(problem("[-inf, -1]", "int", "0"), "0 is outside [-inf, -1]");
  EXPECT_EQ(problem(" [ 1e-12 , 2.5 ] ", "double", "1e-13"), "1e-13 is outside [1e-12, 2.5]");
  EXPECT_EQ(problem("", "double", "-1e9"), "");
}

TEST(ParamRange, ChoicesAreExactAndListedWhenMissed) {
  EXPECT_EQ(problem("sac|dpo|bc", "string", "dpo"), "");
  EXPECT_EQ(problem("sac | dpo | bc", "string", "bc"), "");
  EXPECT_EQ(problem("sac|dpo|bc", "string", "DPO"), "'DPO' is not one of sac, dpo, bc");
  EXPECT_EQ(problem("", "string", "anything"), "");
}

TEST(ParamRange, MalformedRangesSayWhatIsWrong) {
  EXPECT_EQ(syntax_error("[0, 1", "double"), "range '[0, 1' is not of the form [lo, hi], (lo, hi), [lo, hi) or (lo, hi]");
  EXPECT_EQ(syntax_error("[1, 0]", "int"), "range '[1, 0]': the lower bound is above the upper one");
  EXPECT_EQ(syntax_error("[a, 1]", "double"), "range '[a, 1]': bound 'a' is not a number, inf or -inf");
  EXPECT_EQ(syntax_error("[0, 1]", "string"), "range '[0, 1]': an interval needs an int or double parameter, not string");
  EXPECT_EQ(syntax_error("a|b", "bool"), "range 'a|b': choices a|b|c need a string parameter, not bool");
  EXPECT_EQ(syntax_error("a||b", "string"), "range 'a||b': an empty choice");
}

TEST(ParamTable, SpecsCarryNameTypeDefaultRangeAndDocInTableOrder) {
  const std::vector<lwm::ParamSpec> specs = table().specs();
  ASSERT_EQ(specs.size(), 7u);
  EXPECT_STREQ(specs[0].name, "mode");
  EXPECT_STREQ(specs[0].type, "string");
  EXPECT_STREQ(specs[0].range, "fast|slow");
  EXPECT_STREQ(specs[1].type, "int");
  EXPECT_STREQ(specs[2].type, "int");  // a long is an int parameter too
  EXPECT_STREQ(specs[3].type, "double");
  EXPECT_STREQ(specs[3].default_value, "0.1");
  EXPECT_STREQ(specs[4].type, "bool");
  EXPECT_STREQ(specs[6].name, "step");  // the included table's parameters follow
  EXPECT_STREQ(specs[6].doc, "a step");
}

TEST(ParamTable, ParsesEveryFieldIncludedPartsToo) {
  const Options o = table().parse(with({{"mode", "slow"}, {"count", "10"}, {"big", "5000000000"}, {"ratio", "0.5"},
                                        {"on", "off"}, {"step", "0.25"}}));
  EXPECT_EQ(o.mode, "slow");
  EXPECT_EQ(o.count, 10);
  EXPECT_EQ(o.big, 5000000000L);
  EXPECT_EQ(o.ratio, 0.5);
  EXPECT_FALSE(o.on);
  EXPECT_EQ(o.part.step, 0.25);
  const Options d = table().defaults();
  EXPECT_EQ(d.mode, "fast");
  EXPECT_EQ(d.count, 3);
  EXPECT_EQ(d.big, -1);
  EXPECT_TRUE(d.on);
  EXPECT_EQ(d.part.step, 0.01);
}

TEST(ParamTable, ParseChecksRangesAndNamesTheKey) {
  // Params built by hand (as tests do) are checked too, not only those the host validated.
  EXPECT_EQ(parse_error({{"count", "11"}}), "count: 11 is outside [1, 10]");
  EXPECT_EQ(parse_error({{"mode", "medium"}}), "mode: 'medium' is not one of fast, slow");
  EXPECT_EQ(parse_error({{"step", "0"}}), "step: 0 is outside (0, 1]");
  EXPECT_EQ(parse_error({{"ratio", "1"}}), "ratio: 1 is outside [0, 1)");
}

TEST(ParamTable, AnIntFieldRefusesWhatDoesNotFitAnInt) {
  struct Wide {
    int n;
  };
  lwm::ParamTable<Wide> t;
  t.add("n", &Wide::n, "0", "", "an int");
  try {
    t.parse(lwm::Params(std::map<std::string, std::string>{{"n", "4294967296"}}));
    FAIL() << "no error";
  } catch (const lwm::ParamError& e) {
    EXPECT_EQ(e.key, "n");
    EXPECT_EQ(e.problem, "4294967296 does not fit an int");
  }
}

TEST(ParamTable, FingerprintHoldsTheOptionsThatChangeResults) {
  const Options d = table().defaults();
  EXPECT_EQ(table().fingerprint(d), "mode=fast count=3 big=-1 ratio=0.10000000000000001 on=1 step=0.01 ");
  Options o = d;
  o.threads = 8;  // does not change results
  EXPECT_EQ(table().fingerprint(o), table().fingerprint(d));
  o.part.step = 0.02;
  EXPECT_NE(table().fingerprint(o), table().fingerprint(d));
}
