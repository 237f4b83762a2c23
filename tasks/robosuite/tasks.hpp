#pragma once
// The factories of the family's tasks; robosuite_family.cpp lists them by name.
#include "panda_osc_task.hpp"

#include <memory>

namespace lwm::robosuite {

std::unique_ptr<Task> make_lift(const FamilyOptions& family);
std::unique_ptr<Task> make_stack(const FamilyOptions& family);
std::unique_ptr<Task> make_door(const FamilyOptions& family);
std::unique_ptr<Task> make_pick_place_bread(const FamilyOptions& family);
std::unique_ptr<Task> make_pick_place_cereal(const FamilyOptions& family);
std::unique_ptr<Task> make_pick_place_can(const FamilyOptions& family);
std::unique_ptr<Task> make_pick_place_milk(const FamilyOptions& family);
std::unique_ptr<Task> make_nut_assembly_square(const FamilyOptions& family);
std::unique_ptr<Task> make_nut_assembly_round(const FamilyOptions& family);
std::unique_ptr<Task> make_nut_assembly(const FamilyOptions& family);

}  // namespace lwm::robosuite
