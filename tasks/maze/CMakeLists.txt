# Grid mazes for a point agent (docs/maze.md): one task class, layouts in maze_family.cpp.
lwm_add_plugin(lwm_family_maze KIND family NAME maze SOURCES maze_family.cpp maze_task.cpp)
