# Test-only plugins, broken on purpose; built into their own folder (LWM_TEST_PLUGIN_DIR) so that
# the real search path never sees them.
set(test_plugins
  lwm_test_good lwm_test_wrong_abi lwm_test_unresolved lwm_test_duplicate_a lwm_test_duplicate_b
  lwm_test_throwing lwm_test_outlive lwm_test_crashing)
lwm_add_plugin(lwm_test_good KIND world_model NAME good SOURCES good.cpp TEST_ONLY)
lwm_add_plugin(lwm_test_wrong_abi KIND world_model NAME wrong_abi SOURCES wrong_abi.cpp TEST_ONLY)
lwm_add_plugin(lwm_test_unresolved KIND world_model NAME unresolved SOURCES unresolved.cpp TEST_ONLY)
# Two libraries in one folder that declare the same plugin id.
lwm_add_plugin(lwm_test_duplicate_a KIND world_model NAME duplicate SOURCES duplicate.cpp TEST_ONLY)
lwm_add_plugin(lwm_test_duplicate_b KIND world_model NAME duplicate_copy SOURCES duplicate.cpp TEST_ONLY)
lwm_add_plugin(lwm_test_crashing KIND world_model NAME crashing SOURCES crashing.cpp TEST_ONLY)
lwm_add_plugin(lwm_test_throwing KIND world_model NAME throwing SOURCES throwing.cpp TEST_ONLY)
# Without STB_GNU_UNIQUE symbols glibc really unmaps the library at dlclose: products must hold it.
lwm_add_plugin(lwm_test_outlive KIND world_model NAME outlive SOURCES outlive.cpp TEST_ONLY
               FLAGS -fno-gnu-unique)
add_custom_target(lwm_test_plugins DEPENDS ${test_plugins})
