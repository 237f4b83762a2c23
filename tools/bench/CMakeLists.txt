# Benchmarks: print ratios measured side by side in one run (timings never go into unit tests).
file(GLOB LWM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(LWM_BENCH_SOURCES)
  add_executable(lwm_bench ${LWM_BENCH_SOURCES})
  # The bench times the family plugin (loaded with dlopen, as the runner does) against a bare
  # Bullet world, so it needs Bullet directly.
  target_link_libraries(lwm_bench PRIVATE lwm_engine PkgConfig::BULLET ${CMAKE_DL_LIBS})
  target_compile_definitions(lwm_bench PRIVATE
    LWM_PLUGIN_DIR="${LWM_PLUGIN_DIR}" LWM_ASSET_DIR="${LWM_ASSET_DIR}")
endif()
