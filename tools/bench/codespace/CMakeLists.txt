# lwm_bench_codespace: the cost of one program call in a forked child (how codespace/lua runs
# every call) next to the same call run in-process, and next to a bare fork, in one run.
set(LWM_LUA_DIR ${CMAKE_SOURCE_DIR}/plugins/codespace/lua)
add_executable(lwm_bench_codespace codespace_bench.cpp
  ${LWM_LUA_DIR}/lua_sandbox.cpp ${LWM_LUA_DIR}/lua_environment.cpp
  ${LWM_LUA_DIR}/lua_isolation.cpp ${LWM_LUA_DIR}/trajectory_reader.cpp)
target_include_directories(lwm_bench_codespace PRIVATE ${LWM_LUA_DIR})
target_link_libraries(lwm_bench_codespace PRIVATE lwm_engine PkgConfig::LUA)
target_compile_definitions(lwm_bench_codespace PRIVATE
  LWM_PLUGIN_DIR="${LWM_PLUGIN_DIR}" LWM_ASSET_DIR="${LWM_ASSET_DIR}")
add_dependencies(lwm_bench_codespace codespace_lua)
