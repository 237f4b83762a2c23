# lwm_bench_replan: feedback sweep and OMPL replanning times next to an episode's simulation, and
# the lwm-feedback stages end to end on the dynamic-environment tasks.
add_executable(lwm_bench_replan replan_bench.cpp)
target_link_libraries(lwm_bench_replan PRIVATE lwm_engine)
target_compile_definitions(lwm_bench_replan PRIVATE LWM_PLUGIN_DIR="${LWM_PLUGIN_DIR}")
# It loads the families and the lwm-feedback stages; build every plugin first.
get_property(lwm_replan_bench_plugins GLOBAL PROPERTY LWM_PLUGINS)
if(lwm_replan_bench_plugins)
  add_dependencies(lwm_bench_replan ${lwm_replan_bench_plugins})
endif()
