# Test-only plugins, broken on purpose; built into their own folder (LWM_TEST_PLUGIN_DIR).
add_custom_target(lwm_test_plugins)
