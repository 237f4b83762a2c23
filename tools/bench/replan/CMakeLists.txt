# lwm_bench_replan: feedback sweep and OMPL replanning times next to an episode's simulation.
add_executable(lwm_bench_replan replan_bench.cpp)
target_link_libraries(lwm_bench_replan PRIVATE lwm_engine)
target_compile_definitions(lwm_bench_replan PRIVATE LWM_PLUGIN_DIR="${LWM_PLUGIN_DIR}")
if(TARGET lwm_family_metaworld)
  add_dependencies(lwm_bench_replan lwm_family_metaworld)
endif()
