# Meta-World tasks on a Sawyer-like arm. One class and one scene file per task; the shared
# hand, table, reset and observation live in sawyer_xyz_task.
lwm_add_plugin(lwm_family_metaworld KIND family NAME metaworld
  SOURCES metaworld_family.cpp sawyer_xyz_task.cpp reward_shaping.cpp reach_task.cpp)
