# The exported CMake package, <prefix>/lib/cmake/lwm: lwmConfig.cmake (the lwm::engine target,
# its dependencies and lwm_add_plugin), lwmConfigVersion.cmake and lwmTargets.cmake. An
# out-of-tree project writes find_package(lwm) and lwm_add_plugin(...) (docs/sdk.md).
include(CMakePackageConfigHelpers)
set(LWM_CMAKE_DIR lib/cmake/lwm)
install(EXPORT lwmTargets NAMESPACE lwm:: DESTINATION ${LWM_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/lwmConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/cmake/lwmConfig.cmake
                              INSTALL_DESTINATION ${LWM_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_BINDIR CMAKE_INSTALL_LIBDIR)
# 0.x: a minor version may change the plugin ABI, so only the same minor version is compatible;
# the host still checks each plugin's ABI number when it loads it.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/lwmConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/lwmConfig.cmake ${CMAKE_BINARY_DIR}/cmake/lwmConfigVersion.cmake
              ${CMAKE_SOURCE_DIR}/cmake/LwmAddPlugin.cmake
        DESTINATION ${LWM_CMAKE_DIR})
