// The Meta-World family plugin: creates its tasks by name. Adding a task = a class with its
// reset and reward (see reach_task.cpp), a scene file, and one line in kTasks.
#include "tasks.hpp"

#include <lwm/error.hpp>
#include <lwm/plugin.hpp>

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
    {"door-lock", &make_door_lock},
    {"drawer-open", &make_drawer_open},
    {"pick-place", &make_pick_place},
    {"pick-place-wall", &make_pick_place_wall},
    {"bin-picking", &make_bin_picking},
    {"hand-insert", &make_hand_insert},
    {"basketball", &make_basketball},
    {"box-close", &make_box_close},
    {"hammer", &make_hammer},
    {"assembly", &make_assembly},
};

class MetaWorldFamily final : public TaskFamily {
 public:
  MetaWorldFamily(const Params& params, const HostContext& host) {
    options_.assets = host.assets;
    options_.partially_observable = params.flag("partially_observable");
  }

  std::vector<std::string> task_names() const override {
    std::vector<std::string> names;
    for (const auto& [name, make] : kTasks) names.emplace_back(name);
    return names;
  }

  std::unique_ptr<Task> make_task(const std::string& name) const override {
    for (const auto& [known, make] : kTasks)
      if (name == known) return make(options_);
    std::string list;
    for (const auto& n : task_names()) list += (list.empty() ? "" : ", ") + n;
    std::string hint = closest_name(name, task_names());
    throw Error("metaworld: no task '" + name + "'" +
                (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; known: " + list);
  }

 private:
  FamilyOptions options_;
};

}  // namespace

}  // namespace lwm::metaworld

LWM_PLUGIN(lwm::metaworld::MetaWorldFamily, "family", "metaworld", "0.1.0",
           "Meta-World manipulation tasks on a Sawyer-like arm with end-effector delta actions",
           {"partially_observable", "bool", "false",
            "zero the goal in observations (Meta-World's ML benchmark mode)"})
