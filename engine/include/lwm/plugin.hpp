#pragma once
// The plugin ABI. Every plugin library (task family or pipeline stage) is built with the same
// toolchain, in this tree or against an installed lwm (docs/sdk.md), and exports, in this order
// of use by the host:
//   1. `lwm_plugin_abi`       extern "C" const int, checked before anything else is touched;
//   2. `lwm_plugin_manifest`  extern "C" function returning a POD Manifest (kind, name, version,
//                             declared parameters), checked for size;
//   3. `lwm_create`           the factory, a BOOST_DLL_ALIAS imported with import_alias.
// Use LWM_PLUGIN(...) in exactly one source file of the plugin to define all three.
#include <boost/config.hpp>
#include <boost/dll/alias.hpp>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lwm {

/// Bump when any header in engine/include/lwm changes layout or virtual-function order.
// 2: Task::physics(), feedback and replan stages; 3: outcomes are enums; 4: Upsampled (sub-states
// with their waypoints), FeedbackMonitor::prepare, HostContext::library; 5: ParamSpec::range;
// 6: Controller::add_diagnostics; 7: State::elements, ArmTask::elements; 8: TaskFamily::task_sets;
// 9: PlannerOracle::stepped(const StepResult&) (the oracle watches and replans with feedback).
constexpr int kPluginAbi = 9;

/// A manifest's kind is one of the names in kinds.hpp (kKinds): "family" or a stage slot.
extern "C" {
struct ParamSpec {
  const char* name;
  const char* type;           ///< "int", "double", "bool" or "string"
  const char* default_value;  ///< as text, parsed by the host according to `type`
  const char* doc;            ///< one line
  /// Allowed values, ParamRange's syntax (lwm/param_table.hpp): "[lo, hi]" / "(lo, hi)" for
  /// numbers, "a|b|c" for strings; null or "" for any value of the type.
  const char* range = nullptr;
};
struct Manifest {
  int abi;
  unsigned size;  ///< sizeof(Manifest) as the plugin saw it
  const char* kind;
  const char* name;
  const char* version;
  const char* doc;
  const ParamSpec* params;
  int param_count;
};
}

/// Parameter values after validation against the manifest: every declared key is present (the
/// default when not set), no undeclared key is, and every value parses as its declared type.
class Params {
 public:
  Params() = default;
  explicit Params(std::map<std::string, std::string> values) : values_(std::move(values)) {}
  const std::map<std::string, std::string>& values() const { return values_; }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  /// Typed accessors; they throw lwm::Error naming the key when it is absent or malformed.
  std::string str(const std::string& key) const;
  double num(const std::string& key) const;
  long integer(const std::string& key) const;
  bool flag(const std::string& key) const;

 private:
  std::map<std::string, std::string> values_;
};

/// A loaded plugin library (opaque; engine/src/plugin_host.cpp). The library stays loaded while a
/// handle to it lives.
class PluginLibrary;
using LibraryHandle = std::shared_ptr<const PluginLibrary>;

/// What the host tells every plugin it creates.
struct HostContext {
  std::filesystem::path assets;  ///< root of assets/ (robots, scenes, programs, prompts)
  /// The library the plugin is created from; null when it was not loaded by a PluginHost (a
  /// class compiled into the program itself). A plugin keeps it to tie what it hands out to it
  /// (tie_to_library).
  LibraryHandle library;
};

/// Base of every plugin product. Its key function lives in the engine library, so RTTI and
/// dynamic_cast to the stage interfaces work across libraries.
class Plugin {
 public:
  virtual ~Plugin();
};

using Factory = Plugin*(const Params&, const HostContext&);

namespace detail {
/// Engine code, so that the control block's code is the engine's: owns `object`, which
/// `destroy` deletes (also when this throws), and releases `library` after that.
std::shared_ptr<void> own_in_engine(void* object, void (*destroy)(void*), LibraryHandle library);
}  // namespace detail

/// Every object a plugin hands out whose code is the plugin's (a compiled program, a closure: its
/// vtable and destructor live in the library) holds the plugin's library, so that it works after
/// the stage that made it, and the host, are gone:
///
///   result.fn = lwm::tie_to_library(std::make_unique<MyFn>(...), context.library);
///
/// The returned pointer deletes the product first and releases the library after, both from
/// engine code (PluginHost::create holds stages the same way), so no code of the library runs
/// once it may be unmapped. Hence the one rule: the last reference to a product must not be
/// dropped by code of the product's own library. A null `library` only transfers ownership.
template <class T>
std::shared_ptr<T> tie_to_library(std::unique_ptr<T> product, const LibraryHandle& library) {
  T* raw = product.release();  // own_in_engine deletes it from here on, even when it throws
  std::shared_ptr<void> owner = detail::own_in_engine(
      static_cast<void*>(raw), [](void* p) { delete static_cast<T*>(p); }, library);
  return std::shared_ptr<T>(owner, raw);
}

}  // namespace lwm

// Defines the ABI integer, the manifest and the factory of a plugin whose product is CLASS, which
// must have a constructor CLASS(const lwm::Params&, const lwm::HostContext&). The trailing
// arguments are ParamSpec initialisers: {"name", "type", "default", "doc", "range"}. A plugin
// with an option struct declares a ParamTable instead (LWM_PLUGIN_TABLE, lwm/param_table.hpp).
#define LWM_PLUGIN(CLASS, KIND, NAME, VERSION, DOC, ...)                                      \
  extern "C" BOOST_SYMBOL_EXPORT const int lwm_plugin_abi = ::lwm::kPluginAbi;               \
  namespace {                                                                                \
  const ::lwm::ParamSpec lwm_param_specs_[] = {__VA_ARGS__ __VA_OPT__(, ){nullptr, nullptr,  \
                                                                          nullptr, nullptr, nullptr}}; \
  const ::lwm::Manifest lwm_manifest_ = {                                                    \
      ::lwm::kPluginAbi, sizeof(::lwm::Manifest), KIND, NAME, VERSION, DOC, lwm_param_specs_, \
      static_cast<int>(sizeof(lwm_param_specs_) / sizeof(lwm_param_specs_[0])) - 1};         \
  ::lwm::Plugin* lwm_create_(const ::lwm::Params& p, const ::lwm::HostContext& h) {          \
    return new CLASS(p, h);                                                                  \
  }                                                                                          \
  }                                                                                          \
  extern "C" BOOST_SYMBOL_EXPORT const ::lwm::Manifest* lwm_plugin_manifest() {              \
    return &lwm_manifest_;                                                                   \
  }                                                                                          \
  BOOST_DLL_ALIAS(lwm_create_, lwm_create)
