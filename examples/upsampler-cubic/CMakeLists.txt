# An out-of-tree stage plugin: upsample/cubic, built against an installed lwm (docs/sdk.md).
cmake_minimum_required(VERSION 3.22)
project(lwm_upsample_cubic LANGUAGES CXX)
find_package(lwm 0.1 REQUIRED)
lwm_add_plugin(upsample_cubic KIND upsample NAME cubic SOURCES cubic_upsampler.cpp)
