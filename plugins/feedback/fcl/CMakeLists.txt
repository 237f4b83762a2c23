lwm_add_plugin(lwm_feedback_fcl KIND feedback NAME fcl SOURCES fcl_feedback_monitor.cpp)
