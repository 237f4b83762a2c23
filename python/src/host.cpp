#include "host.hpp"

#include <lwm/error.hpp>
#include <lwm/kinds.hpp>

#include <cstdlib>

namespace fs = std::filesystem;

namespace lwm::py {

namespace {

HostPaths& paths() {
  static HostPaths p;
  return p;
}
std::unique_ptr<PluginHost>& host_slot() {
  static std::unique_ptr<PluginHost> h;
  return h;
}

}  // namespace

std::mutex& host_mutex() {
  static std::mutex m;
  return m;
}

void configure(const HostPaths& p) {
  if (host_slot()) throw Error("lwm: the plugin host is already in use; configure it before the first task");
  paths() = p;
}

PluginHost& host() {
  auto& h = host_slot();
  if (!h) {
    // The CLI's order (engine/include/lwm/plugin_host.hpp): LWM_PLUGIN_PATH first, then the
    // module's own plugin folder in place of the executable's.
    std::vector<fs::path> search;
    if (const char* env = std::getenv("LWM_PLUGIN_PATH"); env != nullptr && *env != '\0') {
      const std::string s = env;
      for (std::size_t a = 0; a <= s.size();) {
        const std::size_t b = std::min(s.find(':', a), s.size());
        if (b > a) search.push_back(fs::weakly_canonical(fs::absolute(s.substr(a, b - a))));
        a = b + 1;
      }
    }
    for (const auto& d : paths().plugin_dirs) search.push_back(fs::weakly_canonical(fs::absolute(d)));
    HostContext ctx = PluginHost::default_context();
    const char* env_assets = std::getenv("LWM_ASSETS");
    if ((env_assets == nullptr || *env_assets == '\0') && !paths().assets.empty()) ctx.assets = paths().assets;
    h = std::make_unique<PluginHost>(search, ctx);
  }
  return *h;
}

fs::path config_dir() {
  if (const char* env = std::getenv("LWM_CONFIG"); env != nullptr && *env != '\0') return env;
  if (paths().config.empty()) throw Error("lwm: no config folder known; set LWM_CONFIG");
  return paths().config;
}

std::vector<std::string> task_names() {
  std::vector<std::string> out;
  PluginHost& h = host();
  const std::string kind(kind_name(PluginKind::family));
  for (const auto& family : h.names(kind)) {
    auto f = h.create<TaskFamily>(kind, family);
    for (const auto& t : f->task_names()) out.push_back(family + "/" + t);
  }
  return out;
}

MadeTask make_task(const std::string& full, const std::map<std::string, std::string>& options) {
  const auto slash = full.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == full.size())
    throw Error("'" + full + "' is not a task name: use family/task, e.g. metaworld/reach (lwm.tasks() lists them)");
  PluginHost& h = host();
  MadeTask m;
  m.family = h.create<TaskFamily>(std::string(kind_name(PluginKind::family)), full.substr(0, slash), options);
  m.task = m.family->make_task(full.substr(slash + 1));
  return m;
}

fs::path resolve_pipeline(const std::string& arg) {
  fs::path p(arg);
  if (fs::exists(p)) return p;
  const fs::path dir = config_dir() / "pipelines";
  fs::path named = dir / (arg + ".xml");
  if (p.extension().empty() && fs::exists(named)) return named;
  std::string known;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".xml") known += " " + e.path().stem().string();
  throw Error("pipeline '" + arg + "' is neither a file nor a name in " + dir.string() + " (known:" + known + ")");
}

PipelineConfig pipeline_config(const std::string& pipeline, const std::vector<std::string>& stages,
                               const std::vector<std::string>& sets) {
  PipelineConfig c = load_pipeline(resolve_pipeline(pipeline));
  apply_overrides(c, stages, sets);
  validate_pipeline(c, host());
  return c;
}

}  // namespace lwm::py
