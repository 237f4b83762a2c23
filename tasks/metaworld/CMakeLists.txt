# Meta-World tasks on a Sawyer-like arm. One class (<name>_task.cpp) and one scene file per task;
# the shared hand, table, reset and observation live in sawyer_xyz_task.
file(GLOB METAWORLD_TASK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_task.cpp)
lwm_add_plugin(lwm_family_metaworld KIND family NAME metaworld
  SOURCES metaworld_family.cpp reward_shaping.cpp ${METAWORLD_TASK_SOURCES})
