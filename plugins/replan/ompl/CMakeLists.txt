lwm_add_plugin(lwm_replan_ompl KIND replan NAME ompl SOURCES ompl_replanner.cpp)
