# learner/sac_dpo needs libtorch (Debian: libtorch-dev). Without it the plugin is skipped and the
# rest of the build is unaffected. The torch code is one static library
# shared by the plugin, its tests (tests/learning) and the update benchmark (tools/bench).
if(LWM_WITH_TORCH)
  find_package(Torch QUIET PATHS /usr/lib/x86_64-linux-gnu/cmake/Torch)
endif()
if(NOT Torch_FOUND)
  message(STATUS "libtorch not found: learner/sac_dpo, its tests and lwm_bench_sac are not built")
  return()
endif()

# Torch's imported targets are scoped to this folder; tests/ and tools/bench link them too.
get_property(torch_imported DIRECTORY PROPERTY IMPORTED_TARGETS)
foreach(t ${torch_imported})
  set_target_properties(${t} PROPERTIES IMPORTED_GLOBAL TRUE)
endforeach()

add_library(lwm_sac_core STATIC sac_math.cpp sac_nets.cpp sac_agent.cpp action_chunks.cpp actor_export.cpp sac_options.cpp
  noisy_demos.cpp evaluation.cpp checkpoint.cpp sac_learner.cpp)
target_include_directories(lwm_sac_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lwm_sac_core PUBLIC lwm_engine ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
set_target_properties(lwm_sac_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

lwm_add_plugin(lwm_learner_sac_dpo KIND learner NAME sac_dpo SOURCES sac_dpo_plugin.cpp LIBS lwm_sac_core)
