# Benchmarks: print ratios measured side by side in one run (timings never go into unit tests).
file(GLOB LWM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER LWM_BENCH_SOURCES EXCLUDE REGEX "/sac_update_bench\\.cpp$")  # needs libtorch: below
if(LWM_BENCH_SOURCES)
  add_executable(lwm_bench ${LWM_BENCH_SOURCES})
  target_link_libraries(lwm_bench PRIVATE lwm_engine ${CMAKE_DL_LIBS})
  target_compile_definitions(lwm_bench PRIVATE
    LWM_PLUGIN_DIR="${LWM_PLUGIN_DIR}" LWM_ASSET_DIR="${LWM_ASSET_DIR}")
  # The bench loads every family plugin; build them first.
  get_property(lwm_plugin_targets GLOBAL PROPERTY LWM_PLUGINS)
  foreach(t IN LISTS lwm_plugin_targets)
    if(t MATCHES "^lwm_family_")
      add_dependencies(lwm_bench ${t})
    endif()
  endforeach()
endif()

# SAC/DPO updates per second vs their GEMM floor; needs libtorch (via plugins/learner/sac_dpo).
if(TARGET lwm_sac_core)
  add_executable(lwm_bench_sac sac_update_bench.cpp)
  target_link_libraries(lwm_bench_sac PRIVATE lwm_sac_core)
endif()

# Benchmarks with their own executables live in subfolders.
add_subdirectory(replan)
add_subdirectory(codespace)
add_subdirectory(render)

