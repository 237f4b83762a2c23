#pragma once
// The factories of the family's tasks; metaworld_family.cpp lists them by name.
#include "sawyer_xyz_task.hpp"

#include <memory>

namespace lwm::metaworld {

std::unique_ptr<Task> make_reach(const FamilyOptions& family);
// Tasks with a puck, a plate or a fixture: pushing, reaching past walls, buttons, doors, drawers,
// windows, handles, plates, faucets, a lever, a dial.
std::unique_ptr<Task> make_push(const FamilyOptions& family);
std::unique_ptr<Task> make_push_wall(const FamilyOptions& family);
std::unique_ptr<Task> make_reach_wall(const FamilyOptions& family);
std::unique_ptr<Task> make_button_press(const FamilyOptions& family);
std::unique_ptr<Task> make_button_press_topdown(const FamilyOptions& family);
std::unique_ptr<Task> make_button_press_topdown_wall(const FamilyOptions& family);
std::unique_ptr<Task> make_button_press_wall(const FamilyOptions& family);
std::unique_ptr<Task> make_coffee_button(const FamilyOptions& family);
std::unique_ptr<Task> make_door_open(const FamilyOptions& family);
std::unique_ptr<Task> make_door_close(const FamilyOptions& family);
std::unique_ptr<Task> make_door_lock(const FamilyOptions& family);
std::unique_ptr<Task> make_door_unlock(const FamilyOptions& family);
std::unique_ptr<Task> make_drawer_open(const FamilyOptions& family);
std::unique_ptr<Task> make_drawer_close(const FamilyOptions& family);
std::unique_ptr<Task> make_window_open(const FamilyOptions& family);
std::unique_ptr<Task> make_peg_insert_side(const FamilyOptions& family);
std::unique_ptr<Task> make_window_close(const FamilyOptions& family);
std::unique_ptr<Task> make_handle_press(const FamilyOptions& family);
std::unique_ptr<Task> make_handle_press_side(const FamilyOptions& family);
std::unique_ptr<Task> make_handle_pull(const FamilyOptions& family);
std::unique_ptr<Task> make_handle_pull_side(const FamilyOptions& family);
std::unique_ptr<Task> make_plate_slide(const FamilyOptions& family);
std::unique_ptr<Task> make_plate_slide_side(const FamilyOptions& family);
std::unique_ptr<Task> make_plate_slide_back(const FamilyOptions& family);
std::unique_ptr<Task> make_plate_slide_back_side(const FamilyOptions& family);
std::unique_ptr<Task> make_faucet_open(const FamilyOptions& family);
std::unique_ptr<Task> make_faucet_close(const FamilyOptions& family);
std::unique_ptr<Task> make_lever_pull(const FamilyOptions& family);
std::unique_ptr<Task> make_dial_turn(const FamilyOptions& family);
// Blocks slid over the table (back, into the table's hole, sideways), a ball into a goal.
std::unique_ptr<Task> make_push_back(const FamilyOptions& family);
std::unique_ptr<Task> make_sweep_into(const FamilyOptions& family);
std::unique_ptr<Task> make_sweep(const FamilyOptions& family);
std::unique_ptr<Task> make_soccer(const FamilyOptions& family);
// The coffee machine's mug, slid to under its spout or out from under it.
std::unique_ptr<Task> make_coffee_push(const FamilyOptions& family);
std::unique_ptr<Task> make_coffee_pull(const FamilyOptions& family);
// Objects grasped and carried: picked and placed, out of a hole, onto a shelf, off a peg, out of a
// socket.
std::unique_ptr<Task> make_pick_place(const FamilyOptions& family);
std::unique_ptr<Task> make_pick_place_wall(const FamilyOptions& family);
std::unique_ptr<Task> make_bin_picking(const FamilyOptions& family);
std::unique_ptr<Task> make_hand_insert(const FamilyOptions& family);
std::unique_ptr<Task> make_basketball(const FamilyOptions& family);
std::unique_ptr<Task> make_box_close(const FamilyOptions& family);
std::unique_ptr<Task> make_hammer(const FamilyOptions& family);
std::unique_ptr<Task> make_assembly(const FamilyOptions& family);
std::unique_ptr<Task> make_pick_out_of_hole(const FamilyOptions& family);
std::unique_ptr<Task> make_shelf_place(const FamilyOptions& family);
std::unique_ptr<Task> make_peg_unplug_side(const FamilyOptions& family);
std::unique_ptr<Task> make_disassemble(const FamilyOptions& family);
// A stick grasped and used as a tool on a thermos that slides on the table.
std::unique_ptr<Task> make_stick_push(const FamilyOptions& family);
std::unique_ptr<Task> make_stick_pull(const FamilyOptions& family);

}  // namespace lwm::metaworld
