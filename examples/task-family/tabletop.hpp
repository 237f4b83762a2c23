#pragma once
// family/tabletop: tasks on lwm's Sawyer-like arm and table, built outside the lwm tree against
// its installed headers (docs/sdk.md). One task so far, cube-on-pedestal.
#include <lwm/task.hpp>

#include <filesystem>
#include <memory>

namespace tabletop {

/// Family-wide options, from the family plugin's parameters.
struct Options {
  std::filesystem::path assets;  ///< lwm's assets (the arm's URDF, the table scene)
  std::filesystem::path scenes;  ///< this family's scene files
  double finger_force = 60.0;    ///< N per claw, as metaworld's default (docs/metaworld.md)
};

std::unique_ptr<lwm::Task> make_cube_on_pedestal(const Options& options);

}  // namespace tabletop
