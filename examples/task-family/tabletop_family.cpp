// The family plugin: names its tasks and creates them. LWM_PLUGIN (lwm/plugin.hpp) exports the
// ABI number, the manifest with the parameters and the factory the host loads.
#include "tabletop.hpp"

#include <lwm/error.hpp>
#include <lwm/plugin.hpp>

#include <string>
#include <vector>

namespace tabletop {

namespace {

class TabletopFamily final : public lwm::TaskFamily {
 public:
  TabletopFamily(const lwm::Params& p, const lwm::HostContext& host) {
    options_.assets = host.assets;
    options_.scenes = std::filesystem::path(p.str("scenes").empty() ? TABLETOP_SCENES : p.str("scenes"));
    if (!std::filesystem::is_directory(options_.scenes))
      throw lwm::ParamError("scenes", "folder " + options_.scenes.string() + " does not exist");
    options_.finger_force = p.num("finger_force");
    if (!(options_.finger_force > 0))
      throw lwm::ParamError("finger_force", "must be > 0 N, got " + p.str("finger_force"));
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

LWM_PLUGIN(tabletop::TabletopFamily, "family", "tabletop", "0.1.0",
           "Tabletop tasks on the Sawyer-like arm, built outside the lwm tree (examples/task-family)",
           {"scenes", "string", "", "folder of the family's scene files; empty: the example's scenes/"},
           {"finger_force", "double", "60", "N: the most each claw's servo pushes with"});
