// The offline stand-in for the LLM: serves the task's own reference program from
// assets/programs/<family>/<task>.lua, so the whole loop runs with no network.
#include <lwm/error.hpp>
#include <lwm/param_table.hpp>
#include <lwm/stage.hpp>
#include <lwm/task.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct Options {
  std::string programs;
};

const lwm::ParamTable<Options>& options_table() {
  static const lwm::ParamTable<Options> t = lwm::ParamTable<Options>().add(
      "programs", &Options::programs, "", "", "folder of reference programs; empty: <assets>/programs");
  return t;
}

class ReferenceWorldModel final : public lwm::WorldModel {
 public:
  ReferenceWorldModel(const lwm::Params& p, const lwm::HostContext& host) {
    const std::string dir = options_table().parse(p).programs;
    programs_ = dir.empty() ? host.assets / "programs" : fs::path(dir);
    if (!fs::is_directory(programs_))
      throw lwm::ParamError("programs", "folder " + programs_.string() + " does not exist");
  }

  std::string label() const override {
    return "reference (offline stand-in for the LLM: shipped programs from " + programs_.string() + ")";
  }

  lwm::WorldModelReply propose(const lwm::ProgramRequest& req) override {
    lwm::WorldModelReply reply;
    const std::string name = program_name(req.task.family, req.task.name);
    const fs::path file = programs_ / req.task.family / (name + ".lua");
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      std::vector<std::string> have;
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(programs_ / req.task.family, ec))
        if (e.path().extension() == ".lua") have.push_back(e.path().stem().string());
      std::sort(have.begin(), have.end());
      reply.error = "no reference program " + file.string() + " for task " + req.task.full_name();
      reply.error += have.empty() ? " (the family has none)" : "; the family has:";
      for (const auto& h : have) reply.error += " " + h;
      return reply;
    }
    std::ostringstream text;
    text << in.rdbuf();
    reply.ok = true;
    reply.program.language = "lua";
    reply.program.source = text.str();
    reply.program.origin = "reference:" + req.task.family + "/" + name + ".lua";
    return reply;
  }

  /// A task's own program, or else, for a dynamic-environment variant "<base>-dynamic"
  /// (docs/dynamic.md), its base task's: the variant changes the scene while the episode runs,
  /// not what the program is asked.
  std::string program_name(const std::string& family, const std::string& task) const {
    const std::string base = lwm::base_task_name(task);
    if (base == task || fs::exists(programs_ / family / (task + ".lua"))) return task;
    return base;
  }

 private:
  fs::path programs_;
};

}  // namespace

LWM_PLUGIN_TABLE(ReferenceWorldModel, "world_model", "reference", "1.0.0",
                 "Offline stand-in for the LLM: serves assets/programs/<family>/<task>.lua (a <base>-dynamic task "
                 "without its own: <base>.lua)",
                 options_table());
