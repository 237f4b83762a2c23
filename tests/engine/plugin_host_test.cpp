// The plugin host against real libraries, including ones that are broken on purpose
// (tests/test_plugins/). Error tests assert on the text a user would read.
#include <lwm/plugin_host.hpp>
#include <lwm/stage.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "support/error_of.hpp"

namespace fs = std::filesystem;
using lwm::PluginHost;
using lwm::PluginLoadError;

namespace {

PluginHost test_host() { return PluginHost({LWM_TEST_PLUGIN_DIR}); }

using lwm_test::error_of;

bool mapped(const std::string& needle) {
  std::ifstream maps("/proc/self/maps");
  std::stringstream s;
  s << maps.rdbuf();
  return s.str().find(needle) != std::string::npos;
}

}  // namespace

TEST(PluginHost, FindsGoodPluginWithManifest) {
  PluginHost host = test_host();
  const lwm::PluginInfo& info = host.find("world_model", "good");
  EXPECT_EQ(info.version, "2.3.4");
  ASSERT_EQ(info.params.size(), 4u);
  EXPECT_EQ(info.params[1].name, "count");
  EXPECT_EQ(info.params[1].type, "int");
  EXPECT_EQ(info.params[1].default_value, "3");
  EXPECT_TRUE(fs::path(info.path).is_absolute());
}

TEST(PluginHost, CreatesProductWithValidatedParameters) {
  PluginHost host = test_host();
  auto wm = host.create<lwm::WorldModel>("world_model", "good", {{"greeting", "hi"}, {"count", "7"}});
  EXPECT_EQ(wm->label(), "test:good:hi:7");
  auto defaults = host.create<lwm::WorldModel>("world_model", "good");
  EXPECT_EQ(defaults->label(), "test:good:hello:3");
}

TEST(PluginHost, UnknownParameterNamesClosestDeclaredKey) {
  PluginHost host = test_host();
  std::string msg = error_of([&] { host.create<lwm::WorldModel>("world_model", "good", {{"cuont", "1"}}); });
  EXPECT_NE(msg.find("has no parameter 'cuont'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'count'"), std::string::npos) << msg;
}

TEST(PluginHost, MalformedValuesAreRejectedByType) {
  PluginHost host = test_host();
  EXPECT_NE(error_of([&] { host.create<lwm::WorldModel>("world_model", "good", {{"count", "3.5"}}); })
                .find("is not an integer"), std::string::npos);
  EXPECT_NE(error_of([&] { host.create<lwm::WorldModel>("world_model", "good", {{"ratio", "nan"}}); })
                .find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of([&] { host.create<lwm::WorldModel>("world_model", "good", {{"enabled", "maybe"}}); })
                .find("not a boolean"), std::string::npos);
}

TEST(PluginHost, ValuesOutsideTheDeclaredRangeAreRejectedBeforeTheFactoryRuns) {
  PluginHost host = test_host();
  EXPECT_EQ(host.find("world_model", "good").params[2].range, "[0, 1]");
  EXPECT_EQ(error_of([&] { host.create<lwm::WorldModel>("world_model", "good", {{"ratio", "1.5"}}); }),
            "plugin world_model/good parameter 'ratio' (double): 1.5 is outside [0, 1]");
  EXPECT_EQ(host.create<lwm::WorldModel>("world_model", "good", {{"ratio", "1"}})->label(), "test:good:hello:3");
}

TEST(PluginHost, ALibraryWhoseRangesAreWrongIsRefusedNamingEachParameter) {
  PluginHost host = test_host();
  const std::string msg = error_of([&] { host.find("world_model", "bad_range"); });
  EXPECT_NE(msg.find("its library exists but cannot be used"), std::string::npos) << msg;
  std::string problems;
  for (const auto& p : host.problems()) problems += p + "\n";
  EXPECT_NE(problems.find("lwm_world_model_bad_range.so: parameter 'ratio' default 5 is outside [0, 1]"),
            std::string::npos) << problems;
  EXPECT_NE(problems.find("lwm_world_model_bad_range.so: parameter 'count' default declared with a malformed range "
                          "'one|two': choices a|b|c need a string parameter, not int"),
            std::string::npos) << problems;
}

TEST(PluginHost, MissingPluginListsSearchPathAvailableAndClosest) {
  PluginHost host = test_host();
  std::string msg = error_of([&] { host.find("world_model", "godo"); });
  EXPECT_NE(msg.find("no world_model plugin named 'godo'"), std::string::npos) << msg;
  EXPECT_NE(msg.find(LWM_TEST_PLUGIN_DIR), std::string::npos) << msg;
  EXPECT_NE(msg.find("available:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'good'?"), std::string::npos) << msg;
}

TEST(PluginHost, UnknownKindIsAnError) {
  PluginHost host = test_host();
  std::string msg = error_of([&] { host.find("wordl_model", "good"); });
  EXPECT_NE(msg.find("unknown plugin kind 'wordl_model'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'world_model'"), std::string::npos) << msg;
}

TEST(PluginHost, WrongAbiIsRefusedBeforeUse) {
  PluginHost host = test_host();
  std::string msg = error_of([&] { host.find("world_model", "wrong_abi"); });
  EXPECT_NE(msg.find("built against plugin ABI 999, this host is ABI " + std::to_string(lwm::kPluginAbi)),
            std::string::npos) << msg;
  EXPECT_NE(msg.find("lwm_world_model_wrong_abi.so"), std::string::npos) << msg;
}

TEST(PluginHost, PluginBuiltAgainstOtherHeadersNamesBothAbisAndTheFix) {
  PluginHost host = test_host();
  std::string msg = error_of([&] { host.find("world_model", "other_abi"); });
  EXPECT_NE(msg.find("lwm_world_model_other_abi.so: built against plugin ABI " + std::to_string(lwm::kPluginAbi + 1) +
                     ", this host is ABI " + std::to_string(lwm::kPluginAbi)),
            std::string::npos) << msg;
  EXPECT_NE(msg.find("rebuild the plugin against this lwm"), std::string::npos) << msg;
  EXPECT_NE(msg.find("find_package(lwm)"), std::string::npos) << msg;
}

TEST(PluginHost, UnresolvedSymbolFailsAtLoadUnderRtldNow) {
  PluginHost host = test_host();
  std::string msg = error_of([&] { host.find("world_model", "unresolved"); });
  EXPECT_NE(msg.find("undefined symbol"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lwm_test_function_that_does_not_exist"), std::string::npos) << msg;
  // Listing still works: the broken library is a problem, not a crash.
  bool listed = false;
  for (const auto& p : host.problems()) listed |= p.find("lwm_world_model_unresolved.so") != std::string::npos;
  EXPECT_TRUE(listed);
}

TEST(PluginHost, DuplicateNameInOneFolderIsAmbiguous) {
  PluginHost host = test_host();
  std::string msg = error_of([&] { host.find("world_model", "duplicate"); });
  EXPECT_NE(msg.find("two libraries in one folder declare the same plugin"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lwm_world_model_duplicate.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("lwm_world_model_duplicate_copy.so"), std::string::npos) << msg;
}

TEST(PluginHost, EarlierFolderShadowsLaterOne) {
  fs::path copy = fs::temp_directory_path() / ("lwm-shadow-" + std::to_string(::getpid()));
  fs::create_directories(copy);
  fs::copy_file(fs::path(LWM_TEST_PLUGIN_DIR) / "lwm_world_model_good.so", copy / "lwm_world_model_good.so",
                fs::copy_options::overwrite_existing);
  {
    PluginHost host({copy, LWM_TEST_PLUGIN_DIR});
    const lwm::PluginInfo& info = host.find("world_model", "good");
    EXPECT_EQ(info.path.parent_path(), fs::weakly_canonical(copy));
    ASSERT_EQ(info.shadows.size(), 1u);
  }
  fs::remove_all(copy);
}

TEST(PluginHost, ThrowingFactoryBecomesLoadErrorWithItsMessage) {
  PluginHost host = test_host();
  std::string msg = error_of([&] { host.create<lwm::WorldModel>("world_model", "throwing"); });
  EXPECT_NE(msg.find("its factory failed"), std::string::npos) << msg;
  EXPECT_NE(msg.find("deliberate failure in the constructor"), std::string::npos) << msg;
}

TEST(PluginHost, WrongInterfaceIsRefused) {
  PluginHost host = test_host();
  std::string msg = error_of([&] { host.create<lwm::CodeSpace>("world_model", "good"); });
  EXPECT_NE(msg.find("does not implement"), std::string::npos) << msg;
}

TEST(PluginHost, ProductsOutliveTheHostAndHoldTheirLibrary) {
  std::shared_ptr<lwm::WorldModel> wm;
  {
    PluginHost host = test_host();
    wm = host.create<lwm::WorldModel>("world_model", "outlive");
  }
  // The host (and every handle it had) is gone; the product still runs code of its library.
  lwm::ProgramRequest req;
  EXPECT_EQ(wm->propose(req).program.source, "-- from outlive: still here");
  EXPECT_TRUE(mapped("lwm_world_model_outlive.so"));
  wm.reset();
  // Built with -fno-gnu-unique, the library really goes away with its last product: this is
  // what would have crashed had the product not held it.
  EXPECT_FALSE(mapped("lwm_world_model_outlive.so"));
}

TEST(PluginHost, ACompiledProgramHoldsTheCodeSpacesLibraryAfterTheStageAndTheHostAreGone) {
  // codespace/lua is linked without -z nodelete: its compiled programs (code of the library)
  // hold the library themselves (lwm::tie_to_library).
  std::shared_ptr<lwm::TrajectoryFn> fn;
  {
    PluginHost host({LWM_PLUGIN_DIR});
    auto cs = host.create<lwm::CodeSpace>("codespace", "lua");
    lwm::Program program;
    program.source =
        "function generate_trajectory(init_obj, goal, init_ee, init_gripper)\n"
        "  return { {init_ee, init_obj, goal, 0}, {goal, init_obj, goal, 1} }\n"
        "end\n";
    lwm::CompileResult compiled = cs->compile(program, lwm::TaskSpec{});
    ASSERT_TRUE(compiled.ok()) << compiled.feedback;
    fn = compiled.fn;
  }
  // The code space and the host are gone; the program runs code of the library still.
  ASSERT_TRUE(mapped("lwm_codespace_lua.so"));
  const lwm::PluginInfo* from = lwm::plugin_of(fn);
  ASSERT_NE(from, nullptr);
  EXPECT_EQ(from->id(), "codespace/lua");
  lwm::State s;
  s.goal = lwm::Vec3(0.1, 0.2, 0.3);
  lwm::CallResult r = fn->call(s);
  ASSERT_TRUE(r.ok) << r.feedback;
  ASSERT_EQ(r.waypoints.size(), 2u);
  EXPECT_TRUE(r.waypoints[1].ee.isApprox(s.goal));
  fn.reset();
  EXPECT_FALSE(mapped("lwm_codespace_lua.so")) << "the last program released the library";
}

TEST(PluginHost, OpensOnlyTheKindsAskedFor) {
  // Asking for an upsampler must not map the task families (nor libtorch with a learner).
  PluginHost host({LWM_PLUGIN_DIR});
  EXPECT_NO_THROW(host.find("upsample", "linear"));
  EXPECT_TRUE(mapped("lwm_upsample_linear.so"));
  EXPECT_FALSE(mapped("lwm_family_metaworld.so"));
  EXPECT_FALSE(host.names("family").empty());
  EXPECT_TRUE(mapped("lwm_family_metaworld.so"));
}

TEST(PluginHost, SearchPathOrderIsCliThenEnvThenBesideExecutable) {
  ::setenv("LWM_PLUGIN_PATH", "/tmp/lwm-env-a:/tmp/lwm-env-b", 1);
  auto path = PluginHost::default_search_path({"/tmp/lwm-cli"});
  ::unsetenv("LWM_PLUGIN_PATH");
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[0], fs::path("/tmp/lwm-cli"));
  EXPECT_EQ(path[1], fs::path("/tmp/lwm-env-a"));
  EXPECT_EQ(path[2], fs::path("/tmp/lwm-env-b"));
  EXPECT_EQ(path[3].filename(), "plugins");
  EXPECT_EQ(path[3].parent_path().filename(), "lwm");
}
