# omplConfig.cmake appends Boost and ODE libraries whose development links Debian does not
# install; libompl.so (its first entry) carries those dependencies itself.
list(GET OMPL_LIBRARIES 0 LWM_OMPL_LIBRARY)

# The host engine: one shared library that the CLI and every plugin link against. It holds the
# key functions of the plugin interfaces, so RTTI is shared across libraries.
file(GLOB LWM_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lwm_engine SHARED ${LWM_ENGINE_SOURCES})
add_library(lwm::engine ALIAS lwm_engine)  # the name plugins link, in the tree and installed
set_target_properties(lwm_engine PROPERTIES EXPORT_NAME engine)
target_include_directories(lwm_engine PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:include>
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lwm_engine
  PUBLIC Eigen3::Eigen Boost::headers ${CMAKE_DL_LIBS} Threads::Threads
  PRIVATE tinyxml2::tinyxml2 PkgConfig::URDFDOM PkgConfig::BULLET fcl PkgConfig::CCD
          nlohmann_json::nlohmann_json ${LWM_OMPL_LIBRARY})
# OMPL (path_planner.cpp) stays private: no public header includes it.
target_include_directories(lwm_engine SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_compile_definitions(lwm_engine PRIVATE
  LWM_VERSION="${PROJECT_VERSION}"
  LWM_DEFAULT_ASSET_DIR="${LWM_ASSET_DIR}")
install(TARGETS lwm_engine EXPORT lwmTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/lwm DESTINATION include)
