lwm_add_plugin(lwm_action_newton KIND action NAME newton SOURCES newton_action_planner.cpp)
