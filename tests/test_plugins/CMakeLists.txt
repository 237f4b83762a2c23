# Test-only plugins, broken on purpose; built into their own folder (LWM_TEST_PLUGIN_DIR) so that
# the real search path never sees them.
set(test_plugins
  lwm_test_good lwm_test_wrong_abi lwm_test_unresolved lwm_test_duplicate_a lwm_test_duplicate_b
  lwm_test_throwing lwm_test_outlive lwm_test_crashing lwm_test_other_abi lwm_test_bare_family
  lwm_test_off_waypoints lwm_test_bad_range)
lwm_add_plugin(lwm_test_good KIND world_model NAME good SOURCES good.cpp TEST_ONLY)
lwm_add_plugin(lwm_test_wrong_abi KIND world_model NAME wrong_abi SOURCES wrong_abi.cpp TEST_ONLY)
lwm_add_plugin(lwm_test_unresolved KIND world_model NAME unresolved SOURCES unresolved.cpp TEST_ONLY)
# Two libraries in one folder that declare the same plugin id.
lwm_add_plugin(lwm_test_duplicate_a KIND world_model NAME duplicate SOURCES duplicate.cpp TEST_ONLY)
lwm_add_plugin(lwm_test_duplicate_b KIND world_model NAME duplicate_copy SOURCES duplicate.cpp TEST_ONLY)
# Parameters whose declared ranges are wrong, which the host refuses at load.
lwm_add_plugin(lwm_test_bad_range KIND world_model NAME bad_range SOURCES bad_range.cpp TEST_ONLY)
lwm_add_plugin(lwm_test_crashing KIND world_model NAME crashing SOURCES crashing.cpp TEST_ONLY)
lwm_add_plugin(lwm_test_throwing KIND world_model NAME throwing SOURCES throwing.cpp TEST_ONLY)
# A task without a physics world, which feedback/fcl's sweep refuses at configure time.
lwm_add_plugin(lwm_test_bare_family KIND family NAME bare SOURCES bare_family.cpp TEST_ONLY)
# An upsampler that breaks the contract of lwm::Upsampled, which the engine names.
lwm_add_plugin(lwm_test_off_waypoints KIND upsample NAME off_waypoints SOURCES off_waypoints.cpp TEST_ONLY)
# Without STB_GNU_UNIQUE symbols glibc really unmaps the library at dlclose: products must hold it.
lwm_add_plugin(lwm_test_outlive KIND world_model NAME outlive SOURCES outlive.cpp TEST_ONLY
               FLAGS -fno-gnu-unique)
# Built against another lwm's headers: this tree's lwm/plugin.hpp with the next ABI number, found
# before the engine's own.
set(abi_header ${CMAKE_SOURCE_DIR}/engine/include/lwm/plugin.hpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${abi_header})
file(READ ${abi_header} header)
if(NOT header MATCHES "kPluginAbi = ([0-9]+)")
  message(FATAL_ERROR "${abi_header}: no 'kPluginAbi = <number>' for the other-ABI test plugin")
endif()
math(EXPR other_abi "${CMAKE_MATCH_1} + 1")
string(REGEX REPLACE "kPluginAbi = [0-9]+" "kPluginAbi = ${other_abi}" header "${header}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/other-abi.tmp "${header}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/other-abi.tmp ${CMAKE_CURRENT_BINARY_DIR}/other-abi/lwm/plugin.hpp
               COPYONLY)
lwm_add_plugin(lwm_test_other_abi KIND world_model NAME other_abi SOURCES other_abi.cpp TEST_ONLY)
target_include_directories(lwm_test_other_abi BEFORE PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/other-abi)
target_compile_definitions(lwm_test_other_abi PRIVATE LWM_OTHER_ABI=${other_abi})
add_custom_target(lwm_test_plugins DEPENDS ${test_plugins})
