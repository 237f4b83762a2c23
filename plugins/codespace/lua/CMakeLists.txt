# codespace/lua: the embedded Lua 5.4 sandbox (Debian liblua5.4-dev through pkg-config).
lwm_add_plugin(codespace_lua KIND codespace NAME lua
  SOURCES lua_codespace.cpp lua_server.cpp lua_runner.cpp lua_isolation.cpp lua_sandbox.cpp
          lua_environment.cpp trajectory_reader.cpp
  LIBS PkgConfig::LUA
  # Without STB_GNU_UNIQUE symbols (inline variables of the C++ headers) glibc really unmaps the
  # library with its last user, so tests/engine/plugin_host_test.cpp sees a product that does not
  # hold it fail.
  FLAGS -fno-gnu-unique)
# Compiled programs (TrajectoryFn) can outlive the CodeSpace that made them: each holds the
# library (lwm::tie_to_library, engine/include/lwm/plugin.hpp), which stays mapped while one lives.
