#pragma once
// What each kitchen task's reset draws and what its success rule asks: the one definition that the
// task (kitchen_task.cpp), its texts for the world model (kitchen_family.cpp) and the tests
// (tests/tasks/kitchen_test.cpp) all read. The values are Franka Kitchen's (docs/kitchen.md,
// "Franka Kitchen's definitions"); the kitchen's geometry is the scene file's
// (assets/scenes/kitchen/kitchen.xml).
#include <lwm/state.hpp>

#include <string>
#include <vector>

namespace lwm::kitchen {

/// Success: the task's error below this (BONUS_THRESH): the L2 distance of its joints from their
/// goals, or of the kettle from kKettleGoal.
inline constexpr double kSuccessError = 0.3;

// Reset noise, uniform.
inline constexpr double kArmNoise = 0.01;       ///< rad, per arm joint
inline constexpr double kElementNoise = 0.005;  ///< rad or m towards opening, per element joint
inline constexpr double kKettleNoise = 0.01;    ///< m, in x and y around kKettleStart

/// The kettle's start, on the bottom-left burner, and its goal, the top-left burner
/// (OBS_ELEMENT_GOALS, position part).
inline const Vec3 kKettleStart{-0.269, 0.35, 1.626};
inline const Vec3 kKettleGoal{-0.23, 0.75, 1.62};

/// The joints whose error a task counts and their goals (OBS_ELEMENT_INDICES and
/// OBS_ELEMENT_GOALS); the kettle counts its position instead (no joints).
struct ElementGoals {
  const char* task;
  std::vector<std::string> joints;
  std::vector<double> goals;
};

inline const ElementGoals kMicrowave{"microwave", {"microwave"}, {-0.75}};
inline const ElementGoals kKettle{"kettle", {}, {}};
inline const ElementGoals kLightSwitch{"light-switch", {"light_switch", "light_joint"},
                                       {-0.69, -0.05}};
inline const ElementGoals kSlideCabinet{"slide-cabinet", {"slide_cabinet"}, {0.37}};
inline const ElementGoals kBottomBurner{"bottom-burner", {"knob_Joint_2", "bottom_left_burner"},
                                        {-0.88, -0.01}};
inline const ElementGoals kTopBurner{"top-burner", {"knob_Joint_4", "top_left_burner"},
                                     {-0.92, -0.01}};
inline const ElementGoals kHingeCabinet{"hinge-cabinet",
                                        {"left_hinge_cabinet", "right_hinge_cabinet"}, {0.0, 1.45}};

}  // namespace lwm::kitchen
