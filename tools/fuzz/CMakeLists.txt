# libFuzzer targets (docs/fuzzing.md), built when LWM_FUZZ is on: configure a build folder of its
# own with Debian's clang (tools/fuzz/run does). The top-level CMakeLists.txt instruments every
# library with -fsanitize=fuzzer-no-link,address,undefined; the targets add the fuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LWM_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(openai_dir ${CMAKE_SOURCE_DIR}/plugins/world_model/openai)
set(lua_dir ${CMAKE_SOURCE_DIR}/plugins/codespace/lua)

function(lwm_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;INCLUDES" ${ARGN})
  add_executable(fuzz_${name} ${name}_fuzz.cpp ${F_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE lwm_engine ${F_LIBS})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${F_INCLUDES})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE LWM_FUZZ_ASSET_DIR="${LWM_ASSET_DIR}")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  set_property(GLOBAL APPEND PROPERTY LWM_FUZZERS fuzz_${name})
endfunction()

lwm_add_fuzzer(config_xml)
lwm_add_fuzzer(scene_urdf)
lwm_add_fuzzer(reply SOURCES ${openai_dir}/reply_parser.cpp
  LIBS nlohmann_json::nlohmann_json INCLUDES ${openai_dir})
lwm_add_fuzzer(trajectory SOURCES ${lua_dir}/trajectory_reader.cpp ${lua_dir}/lua_isolation.cpp
  LIBS PkgConfig::LUA INCLUDES ${lua_dir})
lwm_add_fuzzer(llm_cache SOURCES ${openai_dir}/reply_parser.cpp ${openai_dir}/chat_protocol.cpp
  LIBS nlohmann_json::nlohmann_json INCLUDES ${openai_dir})

get_property(fuzzers GLOBAL PROPERTY LWM_FUZZERS)
add_custom_target(lwm_fuzzers DEPENDS ${fuzzers})
