# Franka-Kitchen tasks on a Panda: one scene (assets/scenes/kitchen/kitchen.xml), one task class
# parameterised by the element table in kitchen_family.cpp.
lwm_add_plugin(lwm_family_kitchen KIND family NAME kitchen
  SOURCES kitchen_family.cpp kitchen_task.cpp)
