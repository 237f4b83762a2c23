lwm_add_plugin(lwm_replan_llm KIND replan NAME llm SOURCES llm_replanner.cpp)
