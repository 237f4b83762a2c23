# The `lwm` Python module: a package folder build/python/lwm/ holding the pure-Python files of
# python/lwm/ and the pybind11 extension _lwm. Import it from the build tree with
#   PYTHONPATH=build/python /usr/bin/python3 -c "import lwm"
# Built against Debian's /usr/bin/python3 (the python3 first on PATH may be another interpreter
# without Debian's packages) and Debian's pybind11 (python3-pybind11, pybind11-dev). Without
# them the module is skipped and the rest of the build is unaffected. It links the engine only:
# libtorch stays in the learner plugin, which the host loads when a run needs it.
option(LWM_WITH_PYTHON "Build the lwm Python module when pybind11 is found" ON)
if(NOT LWM_WITH_PYTHON)
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET PATHS /usr/lib/cmake/pybind11)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "pybind11 or Python 3 not found: the lwm Python module is not built")
  return()
endif()
message(STATUS "lwm Python module: ${Python3_EXECUTABLE} (Python ${Python3_VERSION})")
set(LWM_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")

set(LWM_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python)
set(LWM_PYTHON_PACKAGE ${LWM_PYTHON_BUILD_DIR}/lwm)

file(GLOB LWM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(lwm_python MODULE ${LWM_PYTHON_SOURCES})
target_link_libraries(lwm_python PRIVATE lwm_engine lwm_render)
target_include_directories(lwm_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(lwm_python PROPERTIES
  OUTPUT_NAME _lwm
  LIBRARY_OUTPUT_DIRECTORY ${LWM_PYTHON_PACKAGE}
  BUILD_RPATH "${CMAKE_BINARY_DIR}/lib"
  INSTALL_RPATH "$ORIGIN/../../..")  # <prefix>/lib/pythonX.Y/dist-packages/lwm -> <prefix>/lib
# The module is useless without the plugins it loads: build them with it.
get_property(all_plugins GLOBAL PROPERTY LWM_PLUGINS)
add_dependencies(lwm_python ${all_plugins})

# The pure-Python part, copied next to the extension on every build.
file(GLOB LWM_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lwm/*.py)
set(copied)
foreach(f ${LWM_PYTHON_FILES})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${LWM_PYTHON_PACKAGE}/${n}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${LWM_PYTHON_PACKAGE}/${n}
                     DEPENDS ${f})
  list(APPEND copied ${LWM_PYTHON_PACKAGE}/${n})
endforeach()
# Where the module finds plugins, assets and pipelines: the build tree's folders here, the
# installed layout (relative to the package) after `cmake --install`.
set(LWM_PATHS_PLUGINS "'${LWM_PLUGIN_DIR}'")
set(LWM_PATHS_ASSETS "'${LWM_ASSET_DIR}'")
set(LWM_PATHS_CONFIG "'${LWM_CONFIG_DIR}'")
configure_file(paths.py.in ${LWM_PYTHON_PACKAGE}/_paths.py @ONLY)
set(LWM_PATHS_PLUGINS "_here('..', '..', '..', 'lwm', 'plugins')")
set(LWM_PATHS_ASSETS "_here('..', '..', '..', '..', 'share', 'lwm', 'assets')")
set(LWM_PATHS_CONFIG "_here('..', '..', '..', '..', 'share', 'lwm', 'config')")
configure_file(paths.py.in ${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py @ONLY)
add_custom_target(lwm_python_files ALL DEPENDS ${copied})
add_dependencies(lwm_python lwm_python_files)

set(LWM_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages/lwm
    CACHE STRING "where `cmake --install` puts the lwm package, under the prefix")
install(TARGETS lwm_python LIBRARY DESTINATION ${LWM_PYTHON_INSTALL_DIR})
install(FILES ${LWM_PYTHON_FILES} ${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py
        DESTINATION ${LWM_PYTHON_INSTALL_DIR})
