#pragma once
// Declarative plugin parameters. A plugin with options writes one table that binds each
// parameter to a field of its option struct; from it come the manifest's ParamSpecs (name, type,
// default, range, doc), parsing, range checks and the fingerprint of the options that change
// results. The host checks every value against its declared range before a factory runs, so a
// range error names the pipeline file and line where the value was set (docs/sdk.md).
//
//   struct Options { double max_step; };
//   const lwm::ParamTable<Options>& options_table() {
//     static const lwm::ParamTable<Options> t = lwm::ParamTable<Options>().add(
//         "max_step", &Options::max_step, "0.01", "(0, 1]", "largest step between sub-states (m)");
//     return t;
//   }
//   LWM_PLUGIN_TABLE(MyUpsampler, "upsample", "mine", "1.0.0", "doc", options_table());
//   // in MyUpsampler(const lwm::Params& p, const lwm::HostContext&): o_ = options_table().parse(p);
#include <lwm/error.hpp>
#include <lwm/plugin.hpp>

#include <functional>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace lwm {

/// A parameter's declared range (ParamSpec::range), parsed. The text is one of:
///   ""                     any value of the type;
///   "[lo, hi]", "(lo, hi)" an interval for int and double parameters, '[' / ']' closed and
///                          '(' / ')' open ends, the bounds numbers or "inf" / "-inf";
///   "a|b|c"                the choices of a string parameter.
struct ParamRange {
  enum class Form { any, interval, choices };
  Form form = Form::any;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  std::vector<std::string> choices;

  /// Parses `text` for a parameter of manifest type `type` ("int", "double", "bool", "string");
  /// throws lwm::Error saying what is malformed.
  static ParamRange parse(const std::string& text, const std::string& type);
  /// "" when `value`, already valid text of the parameter's type, lies in the range; else the
  /// problem, e.g. "-0.01 is outside (0, 1]" or "'foo' is not one of a, b, c".
  std::string problem(const std::string& value) const;
};

namespace detail {
template <class T>
constexpr const char* manifest_type() {
  if constexpr (std::is_same_v<T, bool>) return "bool";
  else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, long>) return "int";
  else if constexpr (std::is_same_v<T, double>) return "double";
  else {
    static_assert(std::is_same_v<T, std::string>, "a parameter is a bool, int, long, double or std::string");
    return "string";
  }
}
/// The value as fingerprint text: doubles with 17 significant digits, bools as 1 / 0.
std::string fingerprint_text(double v);
}  // namespace detail

/// One table per plugin: every parameter bound to a field of `Options`. Build it once (a static
/// local), then only read it; its strings must be literals, which the manifest points to.
template <class Options>
class ParamTable {
 public:
  /// Declares parameter `name`, bound to `field`. `default_text` is the manifest's default: it
  /// must parse as the field's type and lie in `range` (ParamRange's syntax), which the host
  /// checks when it loads the library. `changes_results` is false for an option that does not
  /// change what is learned or measured (threads, checkpoint cadence); fingerprint() leaves it out.
  template <class T>
  ParamTable& add(const char* name, T Options::*field, const char* default_text, const char* range,
                  const char* doc, bool changes_results = true) {
    Entry e{name, detail::manifest_type<T>(), default_text, range, doc, changes_results, {}, {}};
    e.read = [field](const Params& p, const char* key, Options& o) { read_value(p, key, o.*field); };
    e.text = [field](const Options& o) { return text_of(o.*field); };
    entries_.push_back(e);
    return *this;
  }

  /// Declares every parameter of `sub` (another plugin's table, or one that several share),
  /// bound to the fields of the member `part`.
  template <class Part>
  ParamTable& include(const ParamTable<Part>& sub, Part Options::*part) {
    for (const auto& e : sub.entries_) {
      Entry x{e.name, e.type, e.default_text, e.range, e.doc, e.changes_results, {}, {}};
      x.read = [read = e.read, part](const Params& p, const char* key, Options& o) { read(p, key, o.*part); };
      x.text = [text = e.text, part](const Options& o) { return text(o.*part); };
      entries_.push_back(x);
    }
    return *this;
  }

  /// The manifest's parameters, pointing into this table's literals.
  std::vector<ParamSpec> specs() const {
    std::vector<ParamSpec> out;
    for (const Entry& e : entries_) out.push_back({e.name, e.type, e.default_text, e.doc, e.range});
    return out;
  }

  /// Every field from `params` (which the host has filled with defaults), each checked against
  /// its range; throws lwm::ParamError naming the key. Params built by hand (tests) must hold
  /// every key, as the host's do.
  Options parse(const Params& params) const {
    Options o{};
    for (const Entry& e : entries_) {
      if (std::string why = ParamRange::parse(e.range, e.type).problem(params.str(e.name)); !why.empty())
        throw ParamError(e.name, why);
      e.read(params, e.name, o);
    }
    return o;
  }

  /// Every field at its default.
  Options defaults() const {
    std::map<std::string, std::string> values;
    for (const Entry& e : entries_) values[e.name] = e.default_text;
    return parse(Params(std::move(values)));
  }

  /// "name=value " for every option that changes results, in table order (checkpoints compare it).
  std::string fingerprint(const Options& o) const {
    std::string s;
    for (const Entry& e : entries_)
      if (e.changes_results) s += std::string(e.name) + "=" + e.text(o) + " ";
    return s;
  }

 private:
  struct Entry {
    const char *name, *type, *default_text, *range, *doc;
    bool changes_results;
    std::function<void(const Params&, const char*, Options&)> read;
    std::function<std::string(const Options&)> text;
  };

  static void read_value(const Params& p, const char* key, std::string& v) { v = p.str(key); }
  static void read_value(const Params& p, const char* key, double& v) { v = p.num(key); }
  static void read_value(const Params& p, const char* key, bool& v) { v = p.flag(key); }
  static void read_value(const Params& p, const char* key, long& v) { v = p.integer(key); }
  static void read_value(const Params& p, const char* key, int& v) {
    const long x = p.integer(key);
    if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
      throw ParamError(key, std::to_string(x) + " does not fit an int");
    v = static_cast<int>(x);
  }
  static std::string text_of(const std::string& v) { return v; }
  static std::string text_of(bool v) { return v ? "1" : "0"; }
  static std::string text_of(long v) { return std::to_string(v); }
  static std::string text_of(int v) { return std::to_string(v); }
  static std::string text_of(double v) { return detail::fingerprint_text(v); }

  template <class>
  friend class ParamTable;
  std::vector<Entry> entries_;
};

}  // namespace lwm

// Defines the ABI integer, the manifest and the factory of a plugin whose parameters are the
// ParamTable `TABLE` (an expression naming a table that lives as long as the library, e.g. a
// function returning a static one). CLASS must have a constructor
// CLASS(const lwm::Params&, const lwm::HostContext&). Use it in exactly one source file.
#define LWM_PLUGIN_TABLE(CLASS, KIND, NAME, VERSION, DOC, TABLE)                                     \
  extern "C" BOOST_SYMBOL_EXPORT const int lwm_plugin_abi = ::lwm::kPluginAbi;                      \
  namespace {                                                                                       \
  ::lwm::Plugin* lwm_create_(const ::lwm::Params& p, const ::lwm::HostContext& h) {                 \
    return new CLASS(p, h);                                                                         \
  }                                                                                                 \
  }                                                                                                 \
  extern "C" BOOST_SYMBOL_EXPORT const ::lwm::Manifest* lwm_plugin_manifest() {                     \
    static const std::vector<::lwm::ParamSpec> specs = (TABLE).specs();                             \
    static const ::lwm::Manifest manifest = {::lwm::kPluginAbi, sizeof(::lwm::Manifest), KIND, NAME, \
                                             VERSION, DOC, specs.data(), static_cast<int>(specs.size())}; \
    return &manifest;                                                                               \
  }                                                                                                 \
  BOOST_DLL_ALIAS(lwm_create_, lwm_create)
