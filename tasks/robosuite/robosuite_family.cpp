// The Robosuite family plugin: creates its tasks by name. Adding a task = a class with its reset,
// reward and success rule (see lift_task.cpp), a scene file, and one line in kTasks.
#include "tasks.hpp"

#include <lwm/error.hpp>
#include <lwm/plugin.hpp>

#include <utility>

namespace lwm::robosuite {

namespace {

using Factory = std::unique_ptr<Task> (*)(const FamilyOptions&);
const std::pair<const char*, Factory> kTasks[] = {
    {"lift", &make_lift},
    {"stack", &make_stack},
    {"door", &make_door},
    {"pick-place-bread", &make_pick_place_bread},
    {"pick-place-cereal", &make_pick_place_cereal},
    {"pick-place-can", &make_pick_place_can},
    {"pick-place-milk", &make_pick_place_milk},
    {"nut-assembly-square", &make_nut_assembly_square},
    {"nut-assembly-round", &make_nut_assembly_round},
    {"nut-assembly", &make_nut_assembly},
};

class RobosuiteFamily final : public TaskFamily {
 public:
  RobosuiteFamily(const Params&, const HostContext& host) { options_.assets = host.assets; }

  std::vector<std::string> task_names() const override {
    std::vector<std::string> names;
    for (const auto& [name, make] : kTasks) names.emplace_back(name);
    return names;
  }

  std::unique_ptr<Task> make_task(const std::string& name) const override {
    for (const auto& [known, make] : kTasks)
      if (name == known) return make(options_);
    throw unknown_task_error("robosuite", name, task_names());
  }

 private:
  FamilyOptions options_;
};

}  // namespace

}  // namespace lwm::robosuite

LWM_PLUGIN(lwm::robosuite::RobosuiteFamily, "family", "robosuite", "0.1.0",
           "Robosuite manipulation tasks on a Franka Panda with OSC_POSE delta actions")
