# Robosuite tasks on a Franka Panda. One class (<name>_task.cpp) and one scene file per task;
# the shared arm, OSC_POSE controller, reset and observation live in panda_osc_task.
file(GLOB ROBOSUITE_TASK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_task.cpp)
lwm_add_plugin(lwm_family_robosuite KIND family NAME robosuite
  SOURCES robosuite_family.cpp osc_pose_controller.cpp ${ROBOSUITE_TASK_SOURCES})
