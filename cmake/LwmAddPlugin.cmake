# lwm_add_plugin(<target> KIND <kind> NAME <name> SOURCES ... [LIBS ...] [FLAGS ...] [TEST_ONLY])
#
# Builds one plugin library, lwm_<kind>_<name>.so (the name the plugin host reads the kind from,
# engine/src/plugin_host.cpp), linked against the engine, with hidden visibility. The same
# function serves the lwm tree (CMakeLists.txt) and out-of-tree projects (find_package(lwm),
# docs/sdk.md); only where the library goes differs:
#   - into LWM_PLUGIN_DIR: in the tree <build>/lib/lwm/plugins; out of the tree the project's
#     choice, by default <project build>/plugins (the folder to give `lwm --plugin-path`);
#   - installed into <prefix>/lib/lwm/plugins, where an installed `lwm` of that prefix looks.
# TEST_ONLY (in the tree only): into LWM_TEST_PLUGIN_DIR, never installed.
function(lwm_add_plugin target)
  cmake_parse_arguments(P "TEST_ONLY" "KIND;NAME" "SOURCES;LIBS;FLAGS" ${ARGN})
  if(NOT P_KIND OR NOT P_NAME OR NOT P_SOURCES)
    message(FATAL_ERROR "lwm_add_plugin(${target}): KIND, NAME and SOURCES are required")
  endif()
  if(P_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "lwm_add_plugin(${target}): unknown arguments ${P_UNPARSED_ARGUMENTS}")
  endif()
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE lwm::engine ${P_LIBS})
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME "lwm_${P_KIND}_${P_NAME}"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(P_FLAGS)
    target_compile_options(${target} PRIVATE ${P_FLAGS})
  endif()
  if(P_TEST_ONLY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LWM_TEST_PLUGIN_DIR})
    return()
  endif()
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${LWM_PLUGIN_DIR})
  # Installed: <prefix>/lib/lwm/plugins finds the engine in <prefix>/lib, or out of the tree in
  # lwm's own library folder when the project installs into another prefix.
  if(LWM_IN_TREE)
    set_property(GLOBAL APPEND PROPERTY LWM_PLUGINS ${target})
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
  else()
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..;${LWM_LIBRARY_DIR}")
  endif()
  install(TARGETS ${target} LIBRARY DESTINATION lib/lwm/plugins)
endfunction()
