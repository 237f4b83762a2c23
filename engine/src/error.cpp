#include <lwm/error.hpp>

#include <algorithm>
#include <sstream>

namespace lwm {

Error::~Error() = default;

namespace {
std::string config_message(const std::string& file, int line, const std::string& key,
                           const std::string& problem) {
  std::ostringstream m;
  m << file;
  if (line > 0) m << ":" << line;
  m << ": " << key << ": " << problem;
  return m.str();
}

std::string plugin_message(const PluginLoadError::Details& d) {
  std::ostringstream m;
  m << "cannot use plugin '" << d.requested << "': " << d.reason;
  if (!d.loader_message.empty()) m << "\n  loader said: " << d.loader_message;
  if (!d.resolved_path.empty()) m << "\n  library: " << d.resolved_path;
  if (!d.searched.empty()) {
    m << "\n  searched (in order: --plugin-path, LWM_PLUGIN_PATH, beside the executable):";
    for (const auto& s : d.searched) m << "\n    " << s;
  }
  if (!d.available.empty()) {
    m << "\n  available:";
    for (const auto& a : d.available) m << " " << a;
  }
  if (!d.closest.empty()) m << "\n  did you mean '" << d.closest << "'?";
  return m.str();
}
}  // namespace

ConfigError::ConfigError(std::string file_, int line_, std::string key_, std::string problem_)
    : Error(config_message(file_, line_, key_, problem_)),
      file(std::move(file_)),
      key(std::move(key_)),
      problem(std::move(problem_)),
      line(line_) {}
ConfigError::~ConfigError() = default;

PluginLoadError::PluginLoadError(Details d) : Error(plugin_message(d)), details(std::move(d)) {}
PluginLoadError::~PluginLoadError() = default;

ParamError::ParamError(std::string key_, std::string problem_)
    : Error(key_ + ": " + problem_), key(std::move(key_)), problem(std::move(problem_)) {}
ParamError::~ParamError() = default;

PluginParamError::PluginParamError(Details d, std::string key_, std::string problem_)
    : PluginLoadError(std::move(d)), key(std::move(key_)), problem(std::move(problem_)) {}
PluginParamError::~PluginParamError() = default;

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Plausible only when at most about half of the word differs.
  if (best.empty() || best_d > std::max<std::size_t>(2, word.size() / 2)) return "";
  return best;
}

Error unknown_task_error(const std::string& family, const std::string& name,
                         const std::vector<std::string>& known) {
  std::string list;
  for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
  const std::string hint = closest_name(name, known);
  return Error(family + ": no task '" + name + "'" +
               (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; known: " + list);
}

}  // namespace lwm
