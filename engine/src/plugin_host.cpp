#include <lwm/kinds.hpp>
#include <lwm/param_table.hpp>
#include <lwm/plugin_host.hpp>

#include <boost/dll/import.hpp>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
namespace dll = boost::dll;

namespace lwm {

namespace {

/// Every kind's name (kinds.hpp), for messages that list them.
const std::vector<std::string>& all_kinds() {
  static const std::vector<std::string> names = kind_names([](const KindInfo&) { return true; });
  return names;
}

std::string checked(const char* s) { return s != nullptr ? std::string(s) : std::string(); }

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep))
    if (!cur.empty()) out.push_back(cur);
  return out;
}

/// Problem text for one parameter value, or "" when it is fine.
std::string value_problem(const ParamInfo& p, const std::string& v) {
  if (p.type == "int") {
    long out = 0;
    auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    if (ec != std::errc() || end != v.data() + v.size()) return "'" + v + "' is not an integer";
  } else if (p.type == "double") {
    try {
      std::size_t used = 0;
      double d = std::stod(v, &used);
      if (used != v.size() || !std::isfinite(d)) return "'" + v + "' is not a finite number";
    } catch (const std::exception&) {
      return "'" + v + "' is not a number";
    }
  } else if (p.type == "bool") {
    static const std::set<std::string> ok = {"true", "false", "1", "0", "yes", "no", "on", "off"};
    if (ok.count(v) == 0) return "'" + v + "' is not a boolean (true/false)";
  } else if (p.type != "string") {
    return "declared with unknown type '" + p.type + "'";
  }
  try {
    return ParamRange::parse(p.range, p.type).problem(v);
  } catch (const Error& e) {
    return std::string("declared with a malformed ") + e.what();
  }
}

/// Whether `word` occurs in `text` as a whole identifier.
bool names_word(const std::string& text, const std::string& word) {
  auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const std::size_t end = at + word.size();
    if ((at == 0 || !ident(text[at - 1])) && (end == text.size() || !ident(text[end]))) return true;
  }
  return false;
}

/// The declared parameter a factory's error message is about: the first one it names that was
/// set, else the first one it names at all; "" when it names none.
std::string parameter_named_in(const PluginInfo& info, const std::map<std::string, std::string>& set,
                               const std::string& message) {
  std::string first;
  std::size_t first_at = std::string::npos, set_at = std::string::npos;
  std::string first_set;
  for (const auto& p : info.params) {
    if (p.name.empty() || !names_word(message, p.name)) continue;
    const std::size_t at = message.find(p.name);
    if (at < first_at) { first_at = at; first = p.name; }
    if (set.count(p.name) && at < set_at) { set_at = at; first_set = p.name; }
  }
  return first_set.empty() ? first : first_set;
}

}  // namespace

/// One loaded library. It stays loaded while the host or any product created from it lives.
class PluginLibrary {
 public:
  dll::shared_library lib;
  PluginInfo info;
};

namespace {
/// The deleter of every product that holds its library: an engine class, so the control block
/// that runs it is engine code, and the library is released only after the product is deleted.
struct LibraryOwned {
  void (*destroy)(void*);
  LibraryHandle library;
  void operator()(void* object) const { destroy(object); }  // `library` goes with the control block
};
}  // namespace

namespace detail {
std::shared_ptr<void> own_in_engine(void* object, void (*destroy)(void*), LibraryHandle library) {
  return std::shared_ptr<void>(object, LibraryOwned{destroy, std::move(library)});
}
}  // namespace detail

const PluginInfo* plugin_of(const std::shared_ptr<const void>& product) {
  const LibraryOwned* owned = std::get_deleter<LibraryOwned>(product);
  return owned != nullptr && owned->library != nullptr ? &owned->library->info : nullptr;
}

std::vector<fs::path> PluginHost::default_search_path(const std::vector<std::string>& cli_paths) {
  std::vector<fs::path> out;
  auto add = [&out](const fs::path& p) {
    fs::path abs = fs::weakly_canonical(fs::absolute(p));
    if (std::find(out.begin(), out.end(), abs) == out.end()) out.push_back(abs);
  };
  for (const auto& p : cli_paths) add(p);
  if (const char* env = std::getenv("LWM_PLUGIN_PATH"))
    for (const auto& p : split(env, ':')) add(p);
  add(dll::program_location().parent_path() / ".." / "lib" / "lwm" / "plugins");
  return out;
}

HostContext PluginHost::default_context() {
  HostContext c;
  if (const char* env = std::getenv("LWM_ASSETS"); env != nullptr && *env != '\0') {
    c.assets = fs::absolute(env);
  } else {
    fs::path installed = dll::program_location().parent_path() / ".." / "share" / "lwm" / "assets";
    c.assets = fs::exists(installed) ? fs::weakly_canonical(installed) : fs::path(LWM_DEFAULT_ASSET_DIR);
  }
  return c;
}

/// The kind a plugin file name announces (lwm_<kind>_<name>.so, as lwm_add_plugin names it), or
/// "" when it announces none of the known kinds.
std::string kind_of_file(const fs::path& file) {
  const std::string f = file.filename().string();
  std::string best;
  for (const auto& k : all_kinds())
    if (f.rfind("lwm_" + k + "_", 0) == 0 && k.size() > best.size()) best = k;
  return best;
}

PluginHost::PluginHost(std::vector<fs::path> search_path, HostContext context)
    : search_path_(std::move(search_path)), context_(std::move(context)) {
  // Only list the files here: libraries are opened per kind, when a kind is first asked for, so
  // that e.g. `lwm run` of a pipeline without a learner never maps libtorch.
  for (const auto& dir : search_path_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string f = e.path().filename().string();
      if (e.is_regular_file() && f.rfind("lwm_", 0) == 0 && e.path().extension() == ".so")
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // a fixed order, whatever the file system returns
    for (const auto& f : files) candidates_.push_back({f, kind_of_file(f)});
  }
}

PluginHost::~PluginHost() = default;

void PluginHost::load_kind(const std::string& kind) const {
  if (!loaded_kinds_.insert(kind).second) return;
  std::set<std::string> ids;  // ids of this kind seen in this pass
  for (const auto& [file, file_kind] : candidates_) {
    if (file_kind != kind) continue;
    auto library = std::make_shared<PluginLibrary>();
    try {
      // RTLD_NOW: an unresolved symbol fails here, not later when first called.
      library->lib.load(file, dll::load_mode::rtld_now | dll::load_mode::rtld_local);
    } catch (const std::exception& e) {
      problems_.push_back(file.string() + ": cannot be loaded: " + e.what());
      continue;
    }
    if (!library->lib.has("lwm_plugin_abi") || !library->lib.has("lwm_plugin_manifest")) {
      problems_.push_back(file.string() + ": not an lwm plugin (lwm_plugin_abi or lwm_plugin_manifest missing)");
      continue;
    }
    const int abi = library->lib.get<const int>("lwm_plugin_abi");
    if (abi != kPluginAbi) {
      problems_.push_back(file.string() + ": built against plugin ABI " + std::to_string(abi) +
                          ", this host is ABI " + std::to_string(kPluginAbi) + " (lwm " LWM_VERSION
                          "); rebuild the plugin against this lwm: in its tree, or with find_package(lwm) "
                          "from its install (docs/sdk.md)");
      continue;
    }
    const Manifest* m = library->lib.get<const Manifest*()>("lwm_plugin_manifest")();
    if (m == nullptr || m->size != sizeof(Manifest) || m->abi != kPluginAbi) {
      problems_.push_back(file.string() + ": manifest does not match this host's layout");
      continue;
    }
    PluginInfo info{checked(m->kind), checked(m->name), checked(m->version), checked(m->doc), file, {}, {}};
    for (int i = 0; i < m->param_count; ++i) {
      const ParamSpec& s = m->params[i];
      info.params.push_back(
          {checked(s.name), checked(s.type), checked(s.default_value), checked(s.doc), checked(s.range)});
    }
    if (info.kind != kind) {
      problems_.push_back(file.string() + ": declares kind '" + info.kind + "' but its file name says '" + kind +
                          "' (name plugin files lwm_<kind>_<name>.so; lwm_add_plugin does)");
      continue;
    }
    bool bad_param = false;
    for (const auto& p : info.params) {
      std::string why = value_problem(p, p.default_value);
      if (!why.empty()) {
        problems_.push_back(file.string() + ": parameter '" + p.name + "' default " + why);
        bad_param = true;
      }
    }
    if (bad_param) continue;
    const std::string id = info.id();
    ids.insert(id);
    std::vector<fs::path>& providers = duplicates_[id];
    providers.push_back(file);
    if (providers.size() > 1) continue;  // an earlier folder (or file) already provides it
    library->info = info;
    libraries_[file.string()] = library;
    store_.push_back(std::move(info));
  }
  // Keep only real ambiguities, the same id twice within one folder. Across folders the earlier
  // folder wins, as search order says; `lwm plugins --verbose` shows what it shadows.
  for (const auto& id : ids) {
    auto it = duplicates_.find(id);
    std::set<fs::path> folders;
    bool same_folder = false;
    for (const auto& p : it->second) same_folder |= !folders.insert(p.parent_path()).second;
    if (same_folder) continue;
    for (auto& info : store_)
      if (info.id() == id) info.shadows.assign(it->second.begin() + 1, it->second.end());
    duplicates_.erase(it);
  }
}

void PluginHost::load_all() const {
  for (const auto& k : all_kinds()) load_kind(k);
  for (const auto& [file, file_kind] : candidates_)
    if (file_kind.empty() && unnamed_reported_.insert(file.string()).second)
      problems_.push_back(file.string() + ": its file name names no plugin kind (expected lwm_<kind>_<name>.so)");
}

const std::vector<PluginInfo>& PluginHost::plugins() const {
  load_all();
  listing_.assign(store_.begin(), store_.end());
  std::sort(listing_.begin(), listing_.end(), [](const PluginInfo& a, const PluginInfo& b) {
    return std::tie(a.kind, a.name) < std::tie(b.kind, b.name);
  });
  return listing_;
}

const std::vector<std::string>& PluginHost::problems() const {
  load_all();
  return problems_;
}

std::vector<std::string> PluginHost::names(const std::string& kind) const {
  load_kind(kind);
  std::vector<std::string> out;
  for (const auto& p : store_)
    if (p.kind == kind) out.push_back(p.name);
  std::sort(out.begin(), out.end());
  return out;
}

const PluginInfo& PluginHost::find(const std::string& kind, const std::string& name) const {
  PluginLoadError::Details d;
  d.requested = kind + "/" + name;
  for (const auto& s : search_path_) d.searched.push_back(s.string());
  if (find_kind(kind) == nullptr) {
    d.reason = "unknown plugin kind '" + kind + "'";
    d.available = all_kinds();
    d.closest = closest_name(kind, all_kinds());
    throw PluginLoadError(d);
  }
  load_kind(kind);
  if (auto dup = duplicates_.find(d.requested); dup != duplicates_.end()) {
    d.reason = "two libraries in one folder declare the same plugin:";
    for (const auto& p : dup->second) d.reason += "\n    " + p.string();
    throw PluginLoadError(d);
  }
  for (const auto& p : store_)
    if (p.kind == kind && p.name == name) return p;
  d.available = names(kind);
  d.closest = closest_name(name, d.available);
  // A library named like the request that failed to load explains more than "not found".
  const std::string expected_file = "lwm_" + kind + "_" + name + ".so";
  for (const auto& problem : problems_) {
    if (problem.find(expected_file) != std::string::npos) {
      d.reason = "its library exists but cannot be used";
      d.loader_message = problem;
      throw PluginLoadError(d);
    }
  }
  d.reason = "no " + kind + " plugin named '" + name + "' was found";
  if (!problems_.empty()) {
    d.loader_message = std::to_string(problems_.size()) + " librar" +
                       (problems_.size() == 1 ? "y" : "ies") + " could not be used: " +
                       problems_.front();
  }
  throw PluginLoadError(d);
}

Params PluginHost::validate(const PluginInfo& info, const std::map<std::string, std::string>& values) {
  std::map<std::string, std::string> out;
  for (const auto& p : info.params) out[p.name] = p.default_value;
  std::vector<std::string> declared;
  for (const auto& p : info.params) declared.push_back(p.name);
  for (const auto& [key, value] : values) {
    auto it = std::find_if(info.params.begin(), info.params.end(),
                           [&k = key](const ParamInfo& p) { return p.name == k; });
    if (it == info.params.end()) {
      std::string msg = "plugin " + info.id() + " has no parameter '" + key + "'";
      if (std::string c = closest_name(key, declared); !c.empty()) msg += "; did you mean '" + c + "'?";
      msg += declared.empty() ? " (it declares none)" : " (declared:";
      for (const auto& n : declared) msg += " " + n;
      if (!declared.empty()) msg += ")";
      throw Error(msg);
    }
    if (std::string why = value_problem(*it, value); !why.empty())
      throw Error("plugin " + info.id() + " parameter '" + key + "' (" + it->type + "): " + why);
    out[key] = value;
  }
  return Params(std::move(out));
}

std::shared_ptr<Plugin> PluginHost::create_plugin(const std::string& kind, const std::string& name,
                                                  const std::map<std::string, std::string>& values) {
  const PluginInfo& info = find(kind, name);
  Params params = validate(info, values);
  std::shared_ptr<PluginLibrary> library = libraries_.at(info.path.string());
  HostContext context = context_;
  context.library = library;
  PluginLoadError::Details d;
  d.requested = info.id();
  d.resolved_path = info.path.string();
  Plugin* raw = nullptr;
  try {
    auto factory = dll::import_alias<Factory>(library->lib, "lwm_create");
    raw = factory(params, context);
  } catch (const ParamError& e) {
    d.reason = "its factory refused parameter '" + e.key + "'";
    d.loader_message = info.id() + ": " + e.what();
    throw PluginParamError(d, e.key, e.problem);
  } catch (const std::exception& e) {
    d.reason = "its factory failed";
    d.loader_message = e.what();
    // A message that names a declared parameter is about that parameter's value.
    if (std::string key = parameter_named_in(info, values, e.what()); !key.empty())
      throw PluginParamError(d, key, e.what());
    throw PluginLoadError(d);
  } catch (...) {
    d.reason = "its factory threw something that is not a std::exception";
    throw PluginLoadError(d);
  }
  if (raw == nullptr) {
    d.reason = "its factory returned nothing";
    throw PluginLoadError(d);
  }
  // The product's vtable and destructor are code inside the library: it holds the library, which
  // is released only after the product is gone.
  return tie_to_library(std::unique_ptr<Plugin>(raw), context.library);
}

void PluginHost::throw_wrong_interface(const std::string& kind, const std::string& name) const {
  PluginLoadError::Details d;
  d.requested = kind + "/" + name;
  d.reason = "its product does not implement the " + kind + " interface of this host";
  throw PluginLoadError(d);
}

}  // namespace lwm
