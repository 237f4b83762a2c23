# An out-of-tree stage plugin: upsample/cubic, built against an installed lwm (docs/sdk.md).
cmake_minimum_required(VERSION 3.22)
project(lwm_upsample_cubic LANGUAGES CXX)
find_package(lwm 0.1 REQUIRED)
lwm_add_plugin(upsample_cubic KIND upsample NAME cubic SOURCES cubic_upsampler.cpp)

# The plugin's own test: it loads the library as lwm does and checks the upsampler's contract.
enable_testing()
add_executable(cubic_contract contract_test.cpp)
target_link_libraries(cubic_contract PRIVATE lwm::engine)
add_test(NAME cubic_contract COMMAND cubic_contract ${LWM_PLUGIN_DIR})
