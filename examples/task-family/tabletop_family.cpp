// The family plugin: names its tasks and creates them. LWM_PLUGIN_TABLE (lwm/param_table.hpp)
// exports the ABI number, the manifest with the parameters and the factory the host loads.
#include "tabletop.hpp"

#include <lwm/error.hpp>
#include <lwm/param_table.hpp>

#include <string>
#include <vector>

namespace tabletop {

namespace {

/// The family's parameters as declared: the host checks each against its range before the
/// factory runs.
struct Params {
  std::string scenes;
  double finger_force;
};

const lwm::ParamTable<Params>& params_table() {
  static const lwm::ParamTable<Params> t =
      lwm::ParamTable<Params>()
          .add("scenes", &Params::scenes, "", "", "folder of the family's scene files; empty: the example's scenes/")
          .add("finger_force", &Params::finger_force, "60", "(0, inf)", "N: the most each claw's servo pushes with");
  return t;
}

class TabletopFamily final : public lwm::TaskFamily {
 public:
  TabletopFamily(const lwm::Params& p, const lwm::HostContext& host) {
    const Params params = params_table().parse(p);
    options_.assets = host.assets;
    options_.scenes = std::filesystem::path(params.scenes.empty() ? TABLETOP_SCENES : params.scenes);
    if (!std::filesystem::is_directory(options_.scenes))
      throw lwm::ParamError("scenes", "folder " + options_.scenes.string() + " does not exist");
    options_.finger_force = params.finger_force;
  }

  std::vector<std::string> task_names() const override { return {"cube-on-pedestal"}; }

  std::unique_ptr<lwm::Task> make_task(const std::string& name) const override {
    if (name == "cube-on-pedestal") return make_cube_on_pedestal(options_);
    throw lwm::unknown_task_error("tabletop", name, task_names());
  }

 private:
  Options options_;
};

}  // namespace

}  // namespace tabletop

LWM_PLUGIN_TABLE(tabletop::TabletopFamily, "family", "tabletop", "0.1.0",
                 "Tabletop tasks on the Sawyer-like arm, built outside the lwm tree (examples/task-family)",
                 tabletop::params_table());
