# lwm_bench_render: offscreen frames per second of the renderer (lwm/render.hpp) on Meta-World.
add_executable(lwm_bench_render render_bench.cpp)
target_link_libraries(lwm_bench_render PRIVATE lwm_engine lwm_render)
target_compile_definitions(lwm_bench_render PRIVATE LWM_PLUGIN_DIR="${LWM_PLUGIN_DIR}")
if(TARGET lwm_family_metaworld)
  add_dependencies(lwm_bench_render lwm_family_metaworld)
endif()
