#pragma once
// The factories of the family's tasks; metaworld_family.cpp lists them by name.
#include "sawyer_xyz_task.hpp"

#include <memory>

namespace lwm::metaworld {

std::unique_ptr<Task> make_reach(const FamilyOptions& family);
std::unique_ptr<Task> make_pick_place(const FamilyOptions& family);
std::unique_ptr<Task> make_pick_place_wall(const FamilyOptions& family);

}  // namespace lwm::metaworld
