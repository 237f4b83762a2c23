// The Meta-World family plugin: creates its tasks by name. Adding a task = a class with its
// reset and reward (see reach_task.cpp), a scene file, and one line in kTasks.
#include "tasks.hpp"

#include <lwm/error.hpp>
#include <lwm/param_table.hpp>

#include <algorithm>
#include <utility>

namespace lwm::metaworld {

namespace {

using Factory = std::unique_ptr<Task> (*)(const FamilyOptions&);
const std::pair<const char*, Factory> kTasks[] = {
    {"reach", &make_reach},
    {"push", &make_push},
    {"push-wall", &make_push_wall},
    {"reach-wall", &make_reach_wall},
    {"button-press", &make_button_press},
    {"button-press-topdown", &make_button_press_topdown},
    {"button-press-topdown-wall", &make_button_press_topdown_wall},
    {"button-press-wall", &make_button_press_wall},
    {"door-open", &make_door_open},
    {"door-close", &make_door_close},
    {"door-lock", &make_door_lock},
    {"door-unlock", &make_door_unlock},
    {"drawer-open", &make_drawer_open},
    {"drawer-close", &make_drawer_close},
    {"window-open", &make_window_open},
    {"peg-insert-side", &make_peg_insert_side},
    {"window-close", &make_window_close},
    {"handle-press", &make_handle_press},
    {"handle-press-side", &make_handle_press_side},
    {"handle-pull", &make_handle_pull},
    {"handle-pull-side", &make_handle_pull_side},
    {"plate-slide", &make_plate_slide},
    {"plate-slide-side", &make_plate_slide_side},
    {"plate-slide-back", &make_plate_slide_back},
    {"plate-slide-back-side", &make_plate_slide_back_side},
    {"coffee-button", &make_coffee_button},
    {"faucet-open", &make_faucet_open},
    {"faucet-close", &make_faucet_close},
    {"lever-pull", &make_lever_pull},
    {"dial-turn", &make_dial_turn},
    {"push-back", &make_push_back},
    {"sweep-into", &make_sweep_into},
    {"sweep", &make_sweep},
    {"soccer", &make_soccer},
    {"coffee-push", &make_coffee_push},
    {"coffee-pull", &make_coffee_pull},
    {"pick-place", &make_pick_place},
    {"pick-place-wall", &make_pick_place_wall},
    {"bin-picking", &make_bin_picking},
    {"hand-insert", &make_hand_insert},
    {"basketball", &make_basketball},
    {"box-close", &make_box_close},
    {"hammer", &make_hammer},
    {"assembly", &make_assembly},
    {"pick-out-of-hole", &make_pick_out_of_hole},
    {"shelf-place", &make_shelf_place},
    {"peg-unplug-side", &make_peg_unplug_side},
    {"disassemble", &make_disassemble},
    {"stick-push", &make_stick_push},
    {"stick-pull", &make_stick_pull},
};

// Dynamic-environment variants (docs/dynamic.md): the base task, plus an obstacle that appears
// across one leg of the base task's reference program (assets/programs/metaworld/<base>.lua),
// which the variant is served (world_model/reference). The legs follow those programs.
DynamicObstacle reach_leg() {  // straight from the start to the goal
  return {[](const State& s, Vec3& from, Vec3& to) {
    from = s.ee;
    to = s.goal;
  }};
}
DynamicObstacle push_leg() {  // the slide from the puck to the goal, low over the table
  return {[](const State& s, Vec3& from, Vec3& to) {
    const double z = std::max(0.025, s.obj.z() + 0.005);
    from = {s.obj.x(), s.obj.y(), z};
    to = {s.goal.x(), s.goal.y(), z};
  }};
}
DynamicObstacle pick_place_leg() {  // the carry from above the puck to above the goal
  return {[](const State& s, Vec3& from, Vec3& to) {
    const double z = std::max(s.obj.z() + 0.105, s.goal.z());
    from = {s.obj.x(), s.obj.y(), z};
    to = {s.goal.x(), s.goal.y(), z};
  }};
}
DynamicObstacle reach_wall_leg() {  // from above the start to above the goal, over the wall
  return {[](const State& s, Vec3& from, Vec3& to) {
    const double z = std::max({0.2, s.goal.z(), s.ee.z()});
    from = {s.ee.x(), s.ee.y(), z};
    to = {s.goal.x(), s.goal.y(), z};
  }};
}
DynamicObstacle pick_place_wall_leg() {  // the carry over the wall
  return {[](const State& s, Vec3& from, Vec3& to) {
    const double z = std::max(0.175, s.goal.z());
    from = {s.obj.x(), s.obj.y(), z};
    to = {s.goal.x(), s.goal.y(), z};
  }};
}
DynamicObstacle button_press_leg() {  // the approach from the start to in front of the button
  DynamicObstacle d;
  d.leg = [](const State& s, Vec3& from, Vec3& to) {
    from = s.ee;
    to = {s.obj.x(), s.obj.y() - 0.08, s.obj.z() + 0.015};
  };
  d.min_length = 0.12;  // the claws are closed here: they reach 0.015 m ahead of ee
  d.half_size = {0.06, 0.015, 0.06};
  return d;
}

struct DynamicVariant {
  const char* name;
  Factory base;
  DynamicObstacle (*obstacle)();
};
const DynamicVariant kDynamic[] = {
    {"reach-dynamic", &make_reach, &reach_leg},
    {"push-dynamic", &make_push, &push_leg},
    {"pick-place-dynamic", &make_pick_place, &pick_place_leg},
    {"reach-wall-dynamic", &make_reach_wall, &reach_wall_leg},
    {"pick-place-wall-dynamic", &make_pick_place_wall, &pick_place_wall_leg},
    {"button-press-dynamic", &make_button_press, &button_press_leg},
};

/// The family's parameters as declared.
struct Options {
  bool partially_observable;
  double torsional_friction, rolling_friction, contact_erp, finger_force;
};

const ParamTable<Options>& options_table() {
  using O = Options;
  static const ParamTable<Options> t =
      ParamTable<Options>()
          .add("partially_observable", &O::partially_observable, "false", "",
               "zero the goal in observations (Meta-World's ML benchmark mode)")
          .add("torsional_friction", &O::torsional_friction, "0", "[0, inf)",
               "m: contacts resist spinning about their normal with up to this times the normal force "
               "(soft-finger pads; MuJoCo's torsional friction)")
          .add("rolling_friction", &O::rolling_friction, "0", "[0, inf)",
               "m: contacts resist rolling with up to this times the normal force (MuJoCo's rolling friction; "
               "Bullet needs it above 0 for the torsional friction of two free bodies)")
          .add("contact_erp", &O::contact_erp, "0.2", "(0, 1]",
               "fraction of a contact's penetration removed per physics step (Bullet's erp2), with velocity")
          .add("finger_force", &O::finger_force, "60", "(0, inf)",
               "N: the most each claw's servo pushes with, closing or held open by an object");
  return t;
}

class MetaWorldFamily final : public TaskFamily {
 public:
  MetaWorldFamily(const Params& params, const HostContext& host) {
    const Options o = options_table().parse(params);
    options_.assets = host.assets;
    options_.partially_observable = o.partially_observable;
    options_.physics.torsional_friction = o.torsional_friction;
    options_.physics.rolling_friction = o.rolling_friction;
    options_.physics.contact_erp = o.contact_erp;
    options_.finger_force = o.finger_force;
  }

  std::vector<std::string> task_names() const override {
    std::vector<std::string> names;
    for (const auto& [name, make] : kTasks) names.emplace_back(name);
    for (const DynamicVariant& d : kDynamic) names.emplace_back(d.name);
    return names;
  }

  // Meta-World's benchmark sets (docs/metaworld.md, "Task sets"), in Meta-World's order: MT10's
  // as its list has them, MT50's as Meta-World lists all its environments (env_dict.py's
  // ALL_V3_ENVIRONMENTS, which MT50 is).
  std::vector<TaskSet> task_sets() const override {
    return {{"mt10", "Meta-World's MT10, its ten multi-task training tasks",
             {"reach", "push", "pick-place", "door-open", "drawer-open", "drawer-close",
              "button-press-topdown", "peg-insert-side", "window-open", "window-close"}},
            {"mt50", "Meta-World's MT50, all fifty of its tasks",
             {"assembly", "basketball", "bin-picking", "box-close", "button-press-topdown",
              "button-press-topdown-wall", "button-press", "button-press-wall", "coffee-button",
              "coffee-pull", "coffee-push", "dial-turn", "disassemble", "door-close", "door-lock",
              "door-open", "door-unlock", "hand-insert", "drawer-close", "drawer-open",
              "faucet-open", "faucet-close", "hammer", "handle-press-side", "handle-press",
              "handle-pull-side", "handle-pull", "lever-pull", "pick-place-wall",
              "pick-out-of-hole", "pick-place", "plate-slide", "plate-slide-side",
              "plate-slide-back", "plate-slide-back-side", "peg-insert-side", "peg-unplug-side",
              "soccer", "stick-push", "stick-pull", "push", "push-wall", "push-back", "reach",
              "reach-wall", "shelf-place", "sweep-into", "sweep", "window-open", "window-close"}}};
  }

  std::unique_ptr<Task> make_task(const std::string& name) const override {
    for (const auto& [known, make] : kTasks)
      if (name == known) return make(options_);
    for (const DynamicVariant& d : kDynamic)
      if (name == d.name) {
        FamilyOptions o = options_;
        o.dynamic = d.obstacle;
        return d.base(o);
      }
    throw unknown_task_error("metaworld", name, task_names());
  }

 private:
  FamilyOptions options_;
};

}  // namespace

}  // namespace lwm::metaworld

LWM_PLUGIN_TABLE(lwm::metaworld::MetaWorldFamily, "family", "metaworld", "0.1.0",
                 "Meta-World manipulation tasks on a Sawyer-like arm with end-effector delta actions",
                 lwm::metaworld::options_table())
