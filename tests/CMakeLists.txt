find_package(GTest REQUIRED)
include(GoogleTest)

# Test-only plugins (broken on purpose) live in their own folder, outside the default search path.
add_subdirectory(test_plugins)

# Every tests/<area>/<name>_test.cpp is one test executable, linked against the engine. Tests find
# the build's plugins, test plugins and assets through these definitions.
file(GLOB LWM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*_test.cpp)
# Tests under learning/ need libtorch, through lwm_sac_core (plugins/learner/sac_dpo); without it
# they are not built.
if(NOT TARGET lwm_sac_core)
  list(FILTER LWM_TEST_SOURCES EXCLUDE REGEX "/learning/[^/]*_test\\.cpp$")
endif()
foreach(src ${LWM_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(area_dir ${src} DIRECTORY)
  get_filename_component(area ${area_dir} NAME)
  set(target ${area}_${name})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE lwm_engine GTest::gtest GTest::gtest_main
                                          nlohmann_json::nlohmann_json)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/engine/src ${CMAKE_CURRENT_SOURCE_DIR})
  if(area STREQUAL "learning")
    target_link_libraries(${target} PRIVATE lwm_sac_core)
  endif()
  if(area STREQUAL "render")
    target_link_libraries(${target} PRIVATE lwm_render)
  endif()
  # Task tests read each task's ranges and radii from its family's one definition of them
  # (tasks/<family>/task_ranges.hpp: header-only data, nothing of the plugin is linked).
  if(area STREQUAL "tasks")
    target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/tasks)
  endif()
  target_compile_definitions(${target} PRIVATE
    LWM_TEST_PLUGIN_DIR="${LWM_TEST_PLUGIN_DIR}"
    LWM_PLUGIN_DIR="${LWM_PLUGIN_DIR}"
    LWM_ASSET_DIR="${LWM_ASSET_DIR}"
    LWM_CONFIG_DIR="${LWM_CONFIG_DIR}"
    LWM_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    LWM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(LWM_HAVE_MPI)
    target_compile_definitions(${target} PRIVATE LWM_HAVE_MPI=1)
  endif()
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # Tests that load plugins need them built first.
  get_property(all_plugins GLOBAL PROPERTY LWM_PLUGINS)
  if(all_plugins)
    add_dependencies(${target} ${all_plugins} lwm_test_plugins)
  endif()
  gtest_discover_tests(${target} TEST_PREFIX "${area}." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endforeach()

# The child-process runner and the server of codespace/lua are tested on their own, compiled
# into their tests.
foreach(target plugins_lua_isolation_test plugins_lua_server_test)
  if(TARGET ${target})
    set(lua_dir ${CMAKE_SOURCE_DIR}/plugins/codespace/lua)
    target_sources(${target} PRIVATE ${lua_dir}/lua_isolation.cpp ${lua_dir}/lua_server.cpp
                   ${lua_dir}/lua_runner.cpp ${lua_dir}/lua_sandbox.cpp
                   ${lua_dir}/lua_environment.cpp ${lua_dir}/trajectory_reader.cpp)
    target_include_directories(${target} PRIVATE ${lua_dir})
    target_link_libraries(${target} PRIVATE PkgConfig::LUA)
  endif()
endforeach()

# The Python module's pytest suite (tests/python/), one ctest entry per file, run by the
# interpreter the module is built for (python/CMakeLists.txt) from the build tree.
if(TARGET lwm_python)
  # test_policy.py asks the learner's own Agent for the C++ actor's actions.
  set(probe_env "")
  if(TARGET lwm_sac_core)
    add_executable(lwm_policy_probe python/policy_probe.cpp)
    target_link_libraries(lwm_policy_probe PRIVATE lwm_sac_core)
    set_target_properties(lwm_policy_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    set(probe_env ";LWM_POLICY_PROBE=${CMAKE_BINARY_DIR}/tests/lwm_policy_probe")
  endif()
  file(GLOB LWM_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(f ${LWM_PYTEST_FILES})
    get_filename_component(name ${f} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${LWM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${name} PROPERTIES TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LWM_BIN=${CMAKE_BINARY_DIR}/bin;PYTHONDONTWRITEBYTECODE=1${probe_env}")
  endforeach()
endif()

# world_model/openai's reply parser and chat-answer reader, compiled into their test.
if(TARGET plugins_openai_reply_parser_test)
  set(openai_dir ${CMAKE_SOURCE_DIR}/plugins/world_model/openai)
  target_sources(plugins_openai_reply_parser_test PRIVATE ${openai_dir}/reply_parser.cpp
                 ${openai_dir}/chat_protocol.cpp)
  target_include_directories(plugins_openai_reply_parser_test PRIVATE ${openai_dir})
endif()

# path_planner_test checks PathPlanStatus against OMPL's own texts (engine/src/ompl_status.hpp).
if(TARGET engine_path_planner_test)
  list(GET OMPL_LIBRARIES 0 ompl_library)
  target_include_directories(engine_path_planner_test SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(engine_path_planner_test PRIVATE ${ompl_library})
endif()

# The replay viewer in a real headless browser (tests/viewer/browser_test.mjs): Debian's chromium
# driven by puppeteer-core from tools/viewer/node_modules, both installed by tools/install-deps.
# It exits 77, a skip, only when chromium is absent.
find_program(LWM_NODE node)
if(LWM_NODE)
  add_test(NAME viewer.browser
           COMMAND ${LWM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.mjs --lwm $<TARGET_FILE:lwm>
                   --work ${CMAKE_BINARY_DIR}/tests/viewer-browser
                   --screenshot ${CMAKE_BINARY_DIR}/tests/viewer-browser/view.png)
  set_tests_properties(viewer.browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
else()
  message(WARNING "node not found: the viewer's browser test is left out (tools/install-deps installs it)")
endif()
