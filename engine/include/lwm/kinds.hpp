#pragma once
// The plugin kinds, in one table: the task-family kind, then one kind per pipeline stage slot in
// pipeline order. Everything that names kinds reads it: the plugin host (manifests, file names
// lwm_<kind>_<name>.so), pipeline files (one element per slot), the unit runner, the Python
// module and the conformance test.
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lwm {

enum class PluginKind { family, world_model, codespace, upsample, action, feedback, replan, learner };

struct KindInfo {
  PluginKind kind;
  std::string_view name;       ///< in manifests (LWM_PLUGIN's KIND) and library file names
  std::string_view element;    ///< its element in a pipeline file: <task> for the family, else the slot
  std::string_view interface_name;  ///< the class its products implement (stage.hpp, task.hpp)
  std::string_view doc;        ///< one line
  bool stage;                  ///< a pipeline stage slot (every kind but the family)
  bool planner;                ///< one of the planner's four slots, which come together
  bool (*implemented_by)(const Plugin& product);  ///< whether `product` implements it
};

namespace detail {
template <class Interface>
bool implements(const Plugin& p) {
  return dynamic_cast<const Interface*>(&p) != nullptr;
}
}  // namespace detail

/// Every kind, in PluginKind's order (kKinds[i].kind == PluginKind(i)).
inline constexpr std::array<KindInfo, 8> kKinds = {{
    {PluginKind::family, "family", "task", "TaskFamily", "a family of tasks and their scenes", false, false,
     &detail::implements<TaskFamily>},
    {PluginKind::world_model, "world_model", "world_model", "WorldModel", "writes a program for a task", true,
     true, &detail::implements<WorldModel>},
    {PluginKind::codespace, "codespace", "codespace", "CodeSpace",
     "turns program text into a callable trajectory function, sandboxed", true, true,
     &detail::implements<CodeSpace>},
    {PluginKind::upsample, "upsample", "upsample", "Upsampler", "densifies waypoints into sub-states", true, true,
     &detail::implements<Upsampler>},
    {PluginKind::action, "action", "action", "ActionPlanner",
     "turns (current state, next sub-state) into an action of the task's space", true, true,
     &detail::implements<ActionPlanner>},
    {PluginKind::feedback, "feedback", "feedback", "FeedbackMonitor",
     "watches a plan before and during execution", true, false, &detail::implements<FeedbackMonitor>},
    {PluginKind::replan, "replan", "replan", "Replanner", "repairs a plan after feedback", true, false,
     &detail::implements<Replanner>},
    {PluginKind::learner, "learner", "learner", "Learner",
     "trains a policy from demonstrations and its own interaction", true, false, &detail::implements<Learner>},
}};

constexpr const KindInfo& kind_info(PluginKind k) { return kKinds[static_cast<std::size_t>(k)]; }
constexpr std::string_view kind_name(PluginKind k) { return kind_info(k).name; }

/// The kind whose name is `name`, or nullptr.
constexpr const KindInfo* find_kind(std::string_view name) {
  for (const KindInfo& k : kKinds)
    if (k.name == name) return &k;
  return nullptr;
}

/// The kind whose pipeline-file element is `element`, or nullptr.
constexpr const KindInfo* find_kind_by_element(std::string_view element) {
  for (const KindInfo& k : kKinds)
    if (k.element == element) return &k;
  return nullptr;
}

/// The names of the kinds `keep` selects, in order; e.g. the stage slots:
///   kind_names([](const KindInfo& k) { return k.stage; })
template <class Keep>
std::vector<std::string> kind_names(Keep keep) {
  std::vector<std::string> out;
  for (const KindInfo& k : kKinds)
    if (keep(k)) out.emplace_back(k.name);
  return out;
}

namespace detail {
constexpr bool kinds_in_order() {
  for (std::size_t i = 0; i < kKinds.size(); ++i)
    if (static_cast<std::size_t>(kKinds[i].kind) != i) return false;
  return true;
}
}  // namespace detail
static_assert(detail::kinds_in_order(), "kKinds must list the kinds in PluginKind's order");

}  // namespace lwm
