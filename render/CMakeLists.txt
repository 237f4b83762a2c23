# The offscreen renderer (lwm/render.hpp) of `lwm render` and the Python module's env.render():
# Mesa's OSMesa (libosmesa6-dev, installed by tools/install-deps) draws in software, with no
# window, display or GPU. A library of its own, so the engine does not depend on Mesa.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(lwm_render SHARED src/scene_renderer.cpp src/family_cameras.cpp)
target_include_directories(lwm_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lwm_render PUBLIC lwm_engine PRIVATE PkgConfig::OSMESA)
set_target_properties(lwm_render PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS lwm_render LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
