#pragma once
// The plugin host: discovers plugin libraries, checks their ABI and manifest, validates
// parameters and creates products whose lifetime holds the library. Load from the main thread;
// libraries stay loaded until the host and every product are gone.
#include <lwm/error.hpp>
#include <lwm/plugin.hpp>

#include <deque>
#include <filesystem>
#include <map>
#include <set>
#include <memory>
#include <string>
#include <vector>

namespace lwm {

struct ParamInfo {
  std::string name, type, default_value, doc;
  std::string range;  ///< ParamRange's syntax (lwm/param_table.hpp); "" for any value of the type
};

/// What a manifest declared, copied out of the library.
struct PluginInfo {
  std::string kind, name, version, doc;
  std::filesystem::path path;
  std::vector<ParamInfo> params;
  std::vector<std::filesystem::path> shadows;  ///< same id in later search folders, not used
  std::string id() const { return kind + "/" + name; }
};

/// The plugin whose library `product` holds: a product of PluginHost::create, or an object a
/// plugin tied to its library (tie_to_library, plugin.hpp); nullptr for anything else (e.g. a
/// stage compiled into the program). Valid while the product lives.
const PluginInfo* plugin_of(const std::shared_ptr<const void>& product);

class PluginHost {
 public:
  /// Search order: `cli_paths` (--plugin-path), then LWM_PLUGIN_PATH (colon-separated), then
  /// <folder of the executable>/../lib/lwm/plugins. Relative entries are made absolute.
  static std::vector<std::filesystem::path> default_search_path(
      const std::vector<std::string>& cli_paths = {});

  /// Lists lwm_*.so in the folders (non-recursively). Libraries are opened and their manifests
  /// read per kind, when the kind is first asked for (file names say the kind:
  /// lwm_<kind>_<name>.so). Libraries that fail to load are kept as problems, not thrown, so
  /// listing still works. Not thread-safe: use from one thread.
  explicit PluginHost(std::vector<std::filesystem::path> search_path,
                      HostContext context = default_context());
  ~PluginHost();
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  static HostContext default_context();  ///< assets from LWM_ASSETS or the build's assets/

  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }
  const HostContext& context() const { return context_; }
  /// Every plugin found, sorted by kind then name (opens every library).
  const std::vector<PluginInfo>& plugins() const;
  /// Libraries that were found but could not be used, with the full error text (opens every
  /// library).
  const std::vector<std::string>& problems() const;
  std::vector<std::string> names(const std::string& kind) const;
  /// Throws PluginLoadError (not found / duplicate / load failure), listing what exists.
  const PluginInfo& find(const std::string& kind, const std::string& name) const;

  /// Validates `values` against the manifest: unknown keys and malformed values throw lwm::Error
  /// naming the key and the closest declared one. Returns every declared key with its value.
  static Params validate(const PluginInfo& info, const std::map<std::string, std::string>& values);

  /// Creates a product. Throws PluginLoadError when the library cannot be used, the factory
  /// throws, or the product is not a T. The returned pointer keeps the library loaded.
  template <class T>
  std::shared_ptr<T> create(const std::string& kind, const std::string& name,
                            const std::map<std::string, std::string>& values = {}) {
    std::shared_ptr<Plugin> p = create_plugin(kind, name, values);
    T* t = dynamic_cast<T*>(p.get());
    if (t == nullptr) throw_wrong_interface(kind, name);
    return std::shared_ptr<T>(p, t);
  }
  std::shared_ptr<Plugin> create_plugin(const std::string& kind, const std::string& name,
                                        const std::map<std::string, std::string>& values);

 private:
  [[noreturn]] void throw_wrong_interface(const std::string& kind, const std::string& name) const;
  std::vector<std::filesystem::path> search_path_;
  HostContext context_;
  void load_kind(const std::string& kind) const;
  void load_all() const;
  struct Candidate {
    std::filesystem::path file;
    std::string kind;  ///< from the file name; "" when it names none
  };
  std::vector<Candidate> candidates_;
  // What has been opened so far: a cache filled on demand, hence mutable. store_ is a deque so
  // that references handed out by find() stay valid as more kinds are loaded.
  mutable std::set<std::string> loaded_kinds_, unnamed_reported_;
  mutable std::deque<PluginInfo> store_;
  mutable std::vector<PluginInfo> listing_;
  mutable std::vector<std::string> problems_;
  mutable std::map<std::string, std::vector<std::filesystem::path>> duplicates_;  // id -> ambiguous
  mutable std::map<std::string, std::shared_ptr<PluginLibrary>> libraries_;       // path -> loaded
};

}  // namespace lwm
