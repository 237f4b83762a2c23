cmake_minimum_required(VERSION 3.22)
project(lwm VERSION 0.1.0 LANGUAGES CXX)

# One build: the engine library, the plugins (tasks and stages), the CLI, tests and benchmarks.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")  # no -DNDEBUG: Eigen's asserts stay on (LWM_DEMAND is on in every build)
option(LWM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LWM_WITH_MPI "Build `lwm batch --mpi` when MPI (OpenMPI) is found" ON)
# Checked builds, each in a build folder of its own (docs/sanitizers.md, docs/fuzzing.md).
option(LWM_SANITIZE "Instrument everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LWM_FUZZ "Build the libFuzzer targets of tools/fuzz (Clang; implies the sanitizers)" OFF)
option(LWM_WITH_TORCH "Build learner/sac_dpo and its tests when libtorch is found" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(LWM_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/lwm/plugins)  # <exe>/../lib/lwm/plugins
set(LWM_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/lwm/test-plugins)

include(GNUInstallDirs)
# `cmake --install` lays out <prefix>/bin/lwm, <prefix>/lib/liblwm_engine.so,
# <prefix>/lib/lwm/plugins/, <prefix>/share/lwm/{assets,config,tools} (where the CLI and the plugin
# host look, engine/src/plugin_host.cpp), the Python module (python/CMakeLists.txt), and the SDK:
# <prefix>/include/lwm/ and the CMake package <prefix>/lib/cmake/lwm (cmake/LwmPackage.cmake).
set(CMAKE_INSTALL_LIBDIR lib)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)  # Boost.DLL is header-only; no Boost::dll target on Debian 12
find_package(tinyxml2 REQUIRED)
find_package(fcl REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 QUIET)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)  # double precision
find_package(ompl REQUIRED PATHS /usr/share/ompl/cmake)
set(LWM_HAVE_MPI OFF)
if(LWM_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(LWM_HAVE_MPI ON)
  endif()
endif()
message(STATUS "lwm batch --mpi: ${LWM_HAVE_MPI}")

# Boost 1.74's Boost.DLL uses boost::filesystem paths in its signatures unless BOOST_DLL_USE_STD_FS
# is defined (boost/dll/config.hpp), so every target that sees its types must define it alike;
# with it no Boost.Filesystem library is needed (cmake/lwmConfig.cmake.in passes it on).
add_compile_definitions(BOOST_DLL_USE_STD_FS)
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(LWM_FUZZ)
  # Every library is built with coverage feedback for libFuzzer; only the fuzz targets link the
  # fuzzer's main (tools/fuzz/CMakeLists.txt). Any sanitizer report ends the run as a crash.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
elseif(LWM_SANITIZE)
  # -O1 keeps the reports' stacks readable; a UBSan report aborts the test that caused it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

# Data folders, compiled in as defaults; LWM_ASSETS / --assets override them.
set(LWM_ASSET_DIR ${CMAKE_SOURCE_DIR}/assets)
set(LWM_CONFIG_DIR ${CMAKE_SOURCE_DIR}/config)

# lwm_add_plugin(<target> KIND <kind> NAME <name> SOURCES ...): cmake/LwmAddPlugin.cmake, also
# installed for out-of-tree plugins (find_package(lwm), docs/sdk.md).
set(LWM_IN_TREE ON)
include(cmake/LwmAddPlugin.cmake)

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(plugins)
add_subdirectory(tasks)
add_subdirectory(tools)
add_subdirectory(python)
install(DIRECTORY assets/ DESTINATION share/lwm/assets)
install(DIRECTORY config/ DESTINATION share/lwm/config)
install(DIRECTORY tools/plot DESTINATION share/lwm/tools FILES_MATCHING PATTERN "*.py")
# `lwm view`'s page template and the two three.js files it inlines (tools/cli/view_page.cpp).
install(FILES tools/viewer/view.html tools/viewer/viewer.js tools/viewer/replay_reader.js
        DESTINATION share/lwm/tools/viewer)
install(FILES tools/viewer/node_modules/three/build/three.min.js
        DESTINATION share/lwm/tools/viewer/node_modules/three/build OPTIONAL)
install(FILES tools/viewer/node_modules/three/examples/js/controls/OrbitControls.js
        DESTINATION share/lwm/tools/viewer/node_modules/three/examples/js/controls OPTIONAL)
include(cmake/LwmPackage.cmake)  # the exported CMake package: find_package(lwm)
if(LWM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
