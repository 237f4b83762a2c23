# An out-of-tree task family: family/tabletop, built against an installed lwm (docs/sdk.md).
cmake_minimum_required(VERSION 3.22)
project(lwm_family_tabletop LANGUAGES CXX)
find_package(lwm 0.1 REQUIRED)
lwm_add_plugin(family_tabletop KIND family NAME tabletop
  SOURCES tabletop_family.cpp cube_on_pedestal_task.cpp)
# Where the family reads its scene files unless its `scenes` parameter says otherwise.
target_compile_definitions(family_tabletop PRIVATE TABLETOP_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
