add_executable(lwm lwm.cpp view_page.cpp render_video.cpp)
target_link_libraries(lwm PRIVATE lwm_engine lwm_render)
target_include_directories(lwm PRIVATE /usr/include)  # CLI11 is header-only
target_compile_definitions(lwm PRIVATE LWM_DEFAULT_CONFIG_DIR="${LWM_CONFIG_DIR}"
                                      LWM_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")
# `lwm` is useless without its plugins: build them with it.
get_property(all_plugins GLOBAL PROPERTY LWM_PLUGINS)
add_dependencies(lwm ${all_plugins})
if(LWM_HAVE_MPI)
  target_link_libraries(lwm PRIVATE MPI::MPI_CXX)
  target_compile_definitions(lwm PRIVATE LWM_HAVE_MPI=1)
endif()
set_target_properties(lwm PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS lwm RUNTIME DESTINATION bin)
