// Pipeline files: parsing, overrides, validation against real manifests, effective config.
#include <lwm/batch.hpp>
#include <lwm/pipeline.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "support/plugins.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

fs::path write_temp(const std::string& name, const std::string& text) {
  static const lwm_test::TempDir temp("lwm-pipeline-test");
  const fs::path& dir = temp.path();
  fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

const char* kGood = R"(<?xml version="1.0"?>
<pipeline name="t">
  <run episodes="3" seed="7"/>
  <world_model plugin="reference"/>
  <codespace plugin="lua"/>
  <upsample plugin="linear" max_step="0.02"/>
  <action plugin="newton"/>
</pipeline>
)";

using lwm_test::host;

std::string replace(std::string s, const std::string& a, const std::string& b) {
  s.replace(s.find(a), a.size(), b);
  return s;
}

/// Loads and validates; returns the ConfigError (file, line, key, text) or fails.
lwm::ConfigError config_error(const std::string& text, const std::vector<std::string>& stage = {},
                              const std::vector<std::string>& set = {}) {
  fs::path p = write_temp("p.xml", text);
  try {
    auto c = lwm::load_pipeline(p);
    lwm::apply_overrides(c, stage, set);
    lwm::validate_pipeline(c, host());
  } catch (const lwm::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError";
  return lwm::ConfigError("", 0, "", "");
}

}  // namespace

TEST(Pipeline, ParsesSlotsParametersAndRun) {
  auto c = lwm::load_pipeline(write_temp("p.xml", kGood));
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.stages.at("upsample").plugin, "linear");
  EXPECT_EQ(c.stages.at("upsample").params.at("max_step").value, "0.02");
  EXPECT_EQ(c.stages.at("upsample").params.at("max_step").line, 6);
  EXPECT_EQ(c.run.at("episodes").value, "3");
}

TEST(Pipeline, MisspeltPluginNamesFileLineAndClosest) {
  auto e = config_error(replace(kGood, "\"newton\"", "\"newtno\""));
  EXPECT_NE(e.file.find("p.xml"), std::string::npos);
  EXPECT_EQ(e.line, 7);
  EXPECT_EQ(e.key, "action.plugin");
  EXPECT_NE(std::string(e.what()).find("did you mean 'newton'?"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("p.xml:7: action.plugin"), std::string::npos) << e.what();
}

TEST(Pipeline, AStageRefusedForItsPluginAbiSaysWhy) {
  lwm::PluginHost with_test_plugins({LWM_PLUGIN_DIR, LWM_TEST_PLUGIN_DIR});
  auto c = lwm::load_pipeline(write_temp("p.xml", kGood));
  lwm::apply_overrides(c, {"world_model=other_abi"}, {});
  try {
    lwm::validate_pipeline(c, with_test_plugins);
    ADD_FAILURE() << "no ConfigError";
  } catch (const lwm::ConfigError& e) {
    EXPECT_EQ(e.key, "world_model.plugin");
    const std::string msg = e.what();
    EXPECT_NE(msg.find("no world_model plugin named 'other_abi'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lwm_world_model_other_abi.so: built against plugin ABI " + std::to_string(lwm::kPluginAbi + 1)),
              std::string::npos) << msg;
  }
}

TEST(Pipeline, AMissingPluginListsWhatExistsAndWhereItLooked) {
  auto e = config_error(replace(kGood, "\"newton\"", "\"newtno\""));
  const std::string msg = e.what();
  EXPECT_NE(msg.find("(valid: newton; searched: "), std::string::npos) << msg;
  EXPECT_NE(msg.find(LWM_PLUGIN_DIR), std::string::npos) << msg;
  // A folder with no plugin of the kind says so rather than listing nothing.
  lwm::PluginHost only_tests({LWM_TEST_PLUGIN_DIR});
  auto c = lwm::load_pipeline(write_temp("p.xml", kGood));
  try {
    lwm::validate_pipeline(c, only_tests);
    ADD_FAILURE() << "no ConfigError";
  } catch (const lwm::ConfigError& err) {
    const std::string m = err.what();
    EXPECT_EQ(err.key, "action.plugin") << m;
    EXPECT_NE(m.find("no action plugin named 'newton' (none is installed; searched: " LWM_TEST_PLUGIN_DIR ")"),
              std::string::npos) << m;
  }
}

TEST(Pipeline, UnknownParameterKeyNamesFileLineAndClosest) {
  auto e = config_error(replace(kGood, "max_step=", "max_stpe="));
  EXPECT_EQ(e.line, 6);
  EXPECT_EQ(e.key, "upsample.max_stpe");
  EXPECT_NE(std::string(e.what()).find("did you mean 'max_step'"), std::string::npos) << e.what();
}

TEST(Pipeline, BadParameterValueIsRejected) {
  auto e = config_error(replace(kGood, "max_step=\"0.02\"", "max_step=\"fast\""));
  EXPECT_EQ(e.key, "upsample.max_step");
  EXPECT_NE(std::string(e.what()).find("not a number"), std::string::npos) << e.what();
}

TEST(Pipeline, UnknownSlotElementSuggestsSlot) {
  auto e = config_error(replace(kGood, "<upsample plugin=\"linear\" max_step=\"0.02\"/>",
                                "<upsampel plugin=\"linear\"/>"));
  EXPECT_EQ(e.line, 6);
  EXPECT_EQ(e.key, "upsampel");
  EXPECT_NE(std::string(e.what()).find("did you mean 'upsample'"), std::string::npos) << e.what();
}

TEST(Pipeline, UnknownRunKeyIsAnError) {
  auto e = config_error(replace(kGood, "episodes=", "episdoes="));
  EXPECT_EQ(e.key, "run.episdoes");
  EXPECT_EQ(e.line, 3);
  EXPECT_NE(std::string(e.what()).find("did you mean 'episodes'"), std::string::npos) << e.what();
}

TEST(Pipeline, XmlSyntaxErrorNamesLine) {
  auto e = config_error("<pipeline>\n  <run episodes=\"3\">\n</pipeline>\n");
  EXPECT_EQ(e.key, "xml");
  EXPECT_GT(e.line, 0);
}

TEST(Pipeline, MissingRequiredSlot) {
  auto e = config_error(replace(kGood, "<action plugin=\"newton\"/>", ""));
  EXPECT_EQ(e.key, "action");
}

TEST(Pipeline, CommandLineOverrides) {
  auto c = lwm::load_pipeline(write_temp("p.xml", kGood));
  lwm::apply_overrides(c, {"upsample=linear"}, {"upsample.max_step=0.005", "run.episodes=9", "task.name=metaworld/reach"});
  EXPECT_EQ(c.stages.at("upsample").params.at("max_step").value, "0.005");
  EXPECT_EQ(c.stages.at("upsample").params.at("max_step").origin, "--set");
  EXPECT_EQ(c.run.at("episodes").value, "9");
  EXPECT_EQ(c.task.value, "metaworld/reach");
  // Replacing a stage's plugin drops the parameters that belonged to the old one.
  lwm::apply_overrides(c, {"action=other"}, {});
  EXPECT_EQ(c.stages.at("action").plugin, "other");
  EXPECT_TRUE(c.stages.at("action").params.empty());
}

TEST(Pipeline, MalformedOverridesAreErrors) {
  auto c = lwm::load_pipeline(write_temp("p.xml", kGood));
  EXPECT_THROW(lwm::apply_overrides(c, {"action"}, {}), lwm::ConfigError);
  EXPECT_THROW(lwm::apply_overrides(c, {"acton=newton"}, {}), lwm::ConfigError);
  EXPECT_THROW(lwm::apply_overrides(c, {}, {"max_step=3"}), lwm::ConfigError);
  EXPECT_THROW(lwm::apply_overrides(c, {}, {"feedback.x=3"}), lwm::ConfigError);
  EXPECT_EQ(config_error(kGood, {}, {"run.gripper_steps=0"}).key, "run.gripper_steps");
  auto e = config_error(kGood, {}, {"upsample.max_stp=0.1"});
  EXPECT_EQ(e.file, "--set");
  EXPECT_NE(std::string(e.what()).find("did you mean 'max_step'"), std::string::npos) << e.what();
}

TEST(Pipeline, EffectiveConfigHasDefaultsAndLoadsAgain) {
  auto c = lwm::load_pipeline(write_temp("p.xml", kGood));
  lwm::apply_overrides(c, {}, {"run.seed=11"});
  lwm::validate_pipeline(c, host());
  EXPECT_EQ(c.run_config.seed, 11u);
  EXPECT_EQ(c.run_config.episodes, 3);
  std::string xml = lwm::effective_pipeline_xml(c, host());
  EXPECT_NE(xml.find("iterations=\"4\""), std::string::npos) << xml;  // a default, written out
  auto again = lwm::load_pipeline(write_temp("effective.xml", xml));
  lwm::validate_pipeline(again, host());
  EXPECT_EQ(again.run_config.seed, 11u);
  const std::string xml2 = lwm::effective_pipeline_xml(again, host());
  EXPECT_EQ(xml2.substr(xml2.find("<run")), xml.substr(xml.find("<run")));
}

TEST(Pipeline, FeedbackStagesAndMaxReplans) {
  const std::string fb = replace(kGood, "<action plugin=\"newton\"/>",
                                 "<action plugin=\"newton\"/>\n  <feedback plugin=\"fcl\"/>\n"
                                 "  <replan plugin=\"ompl\" planner=\"RRTstar\"/>");
  auto c = lwm::load_pipeline(write_temp("fb.xml", replace(fb, "seed=\"7\"", "seed=\"7\" max_replans=\"5\"")));
  lwm::validate_pipeline(c, host());
  EXPECT_EQ(c.run_config.max_replans, 5);
  const std::string xml = lwm::effective_pipeline_xml(c, host());
  EXPECT_NE(xml.find("max_replans=\"5\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("planner=\"RRTstar\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("jam_force=\"150\""), std::string::npos) << xml;  // a feedback default, written out

  auto e = config_error(replace(kGood, "<action plugin=\"newton\"/>",
                                "<action plugin=\"newton\"/>\n  <replan plugin=\"ompl\"/>"));
  EXPECT_EQ(e.key, "replan");
  EXPECT_EQ(e.line, 8);
  EXPECT_NE(std::string(e.what()).find("needs a <feedback> stage too"), std::string::npos) << e.what();
  EXPECT_EQ(config_error(fb, {}, {"run.max_replans=-1"}).key, "run.max_replans");
}

TEST(Pipeline, RunParametersParseWithoutAHost) {
  auto c = lwm::load_pipeline(write_temp("run.xml", replace(kGood, "seed=\"7\"", "seed=\"7\" budget=\"-1\"")));
  try {
    (void)lwm::run_config_of(c);
    ADD_FAILURE() << "budget -1 accepted";
  } catch (const lwm::ConfigError& e) {
    EXPECT_EQ(e.key, "run.budget");
    EXPECT_EQ(e.line, 3);
  }
  c.run.erase("budget");
  const lwm::RunConfig r = lwm::run_config_of(c);
  EXPECT_EQ(r.episodes, 3);
  EXPECT_EQ(r.seed, 7u);
}

namespace {

/// The ConfigError of an experiment file, or a failure.
lwm::ConfigError experiment_error(const std::string& body) {
  const fs::path p = write_temp("e.xml", "<experiment name=\"e\">\n<task name=\"maze/u\"/><pipeline name=\"lwm\"/>\n" +
                                             body + "\n</experiment>\n");
  try {
    (void)lwm::load_experiment(p);
  } catch (const lwm::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError for " << body;
  return lwm::ConfigError("", 0, "", "");
}

}  // namespace

// Found by review while writing tools/fuzz/config_xml_fuzz.cpp: <seeds count="18446744073709551615"> pushed seeds until
// memory ran out, and a range past 2^64 - 1 wrapped around to seed 0.
TEST(Experiment, ASeedCountBeyondAMillionOrPast2To64IsAnError) {
  const lwm::ConfigError huge = experiment_error(R"(<seeds first="0" count="18446744073709551615"/>)");
  EXPECT_EQ(huge.key, "seeds.count");
  EXPECT_EQ(huge.line, 3);
  EXPECT_NE(huge.problem.find("at most 1000000"), std::string::npos) << huge.what();
  const lwm::ConfigError wraps = experiment_error(R"(<seeds first="18446744073709551615" count="2"/>)");
  EXPECT_EQ(wraps.key, "seeds.count");
  EXPECT_NE(wraps.problem.find("run past 18446744073709551615"), std::string::npos) << wraps.what();

  const fs::path p = write_temp("last.xml", R"(<experiment><task name="maze/u"/><pipeline name="lwm"/>
<seeds first="18446744073709551615" count="1"/></experiment>)");
  EXPECT_EQ(lwm::load_experiment(p).seeds, std::vector<std::uint64_t>{UINT64_MAX});
}

TEST(Experiment, AUnitTimeoutMustBeAWholeNumberOfSecondsAtLeastZero) {
  for (const char* bad : {"-5", "nan", "inf", "5 min", "", "1e999"}) {
    const lwm::ConfigError e = experiment_error(std::string("<limits unit_timeout_s=\"") + bad + "\"/>");
    EXPECT_EQ(e.key, "limits.unit_timeout_s") << bad;
    EXPECT_NE(e.problem.find("is not a number of seconds >= 0"), std::string::npos) << e.what();
  }
  const fs::path p = write_temp("limit.xml", R"(<experiment><task name="maze/u"/><pipeline name="lwm"/>
<limits unit_timeout_s="2.5"/></experiment>)");
  EXPECT_EQ(lwm::load_experiment(p).unit_timeout_s, 2.5);
}
