# codespace/lua: the embedded Lua 5.4 sandbox (Debian liblua5.4-dev through pkg-config).
lwm_add_plugin(codespace_lua KIND codespace NAME lua
  SOURCES lua_codespace.cpp lua_server.cpp lua_runner.cpp lua_isolation.cpp lua_sandbox.cpp
          lua_environment.cpp trajectory_reader.cpp
  LIBS PkgConfig::LUA)
# Compiled programs (TrajectoryFn) are plugin objects that can outlive the CodeSpace that made
# them; keep the library mapped once loaded so their code never disappears under them.
target_link_options(codespace_lua PRIVATE -Wl,-z,nodelete)
