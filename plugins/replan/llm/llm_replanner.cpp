// Replanning by the world model first, as in the paper: the feedback text and the previous
// program go back to the world model for up to `attempts` new programs; each is compiled in the
// code space, called on the current state and its path checked in the FCL mirror. The first
// good one replaces the program for the rest of the episode and for later episodes. When every
// attempt fails (or the world model hands back the same program, as the offline reference model
// does), the OMPL detour is the fallback.
#include "../ompl_detour.hpp"

#include <lwm/text.hpp>

#include <optional>
#include <sstream>

namespace {

using lwm::fmt_fixed;
using lwm::Vec3;

/// Why one attempt at a new program failed. Asking the world model again helps after some
/// reasons (the feedback then says what went wrong) and not after others.
enum class AttemptFailure {
  world_model,     ///< the world model gave no reply
  unchanged,       ///< it handed back the same program
  compile_error,   ///< the new program did not compile
  call_error,      ///< it failed on the current state
  no_waypoints,    ///< it returned none
  still_collides,  ///< its path still runs the gripper into the scene
};

struct Failure {
  AttemptFailure reason;
  std::string detail;  ///< what follows the reason's words

  /// The sentence for the note and the next attempt's feedback.
  std::string text() const {
    switch (reason) {
      case AttemptFailure::world_model: return "world model: " + detail;
      case AttemptFailure::unchanged: return "unchanged: the world model returned the same program";
      case AttemptFailure::compile_error: return "the program did not compile: " + detail;
      case AttemptFailure::call_error: return "the program failed on the current state: " + detail;
      case AttemptFailure::no_waypoints: return "the program returned no waypoints";
      case AttemptFailure::still_collides: return "the new program's path still runs the gripper into " + detail;
    }
    return detail;
  }
  /// False when asking again would give the same answer.
  bool retry_helps() const { return reason != AttemptFailure::unchanged && reason != AttemptFailure::world_model; }
};

/// The plugin's parameters as declared.
struct Options {
  int attempts;
  std::string fallback;
  bool check;
  lwm::replan::DetourParams detour;
};

const lwm::ParamTable<Options>& options_table() {
  static const lwm::ParamTable<Options> t =
      lwm::ParamTable<Options>()
          .add("attempts", &Options::attempts, "2", "[0, 100]", "new programs asked of the world model per replan at most (K)")
          .add("fallback", &Options::fallback, "ompl", "ompl|none", "when every attempt fails: ompl (an OMPL detour) or none")
          .add("check", &Options::check, "true", "", "sweep each new program's path in the FCL mirror before accepting it")
          .include(lwm::replan::detour_table(), &Options::detour);
  return t;
}

class LlmReplanner final : public lwm::Replanner {
 public:
  LlmReplanner(const lwm::Params& p, const lwm::HostContext&) : LlmReplanner(options_table().parse(p)) {}
  explicit LlmReplanner(const Options& o)
      : attempts_(o.attempts), fallback_(o.fallback), check_(o.check), detour_(o.detour) {}

  lwm::ReplanResult replan(const lwm::ReplanRequest& r) override {
    lwm::ReplanResult out;
    std::string why;
    if (r.world_model == nullptr || r.codespace == nullptr) {
      why = "no world model or code space to ask";
    } else {
      std::string feedback = context(r);
      for (int a = 1; a <= attempts_ && !out.ok; ++a) {
        const std::optional<Failure> failure = attempt(r, feedback, out);
        if (!failure) {
          out.note = "LLM: attempt " + std::to_string(a) + " of " + std::to_string(attempts_) +
                     " gave a new program (" + out.program.origin + ", " + std::to_string(out.waypoints.size()) +
                     " waypoints)";
          return out;
        }
        why += (why.empty() ? "" : "; ") + ("attempt " + std::to_string(a) + ": " + failure->text());
        if (!failure->retry_helps()) break;
        feedback = context(r) + " Your previous attempt failed too: " + failure->text();
      }
      if (attempts_ == 0) why = "attempts = 0";
    }
    if (fallback_ == "ompl") {
      lwm::ReplanResult d = detour_.replan(r);
      d.llm_calls = out.llm_calls;
      d.cache_hits = out.cache_hits;
      d.note = "LLM: " + why + "; fallback " + d.note;
      return d;
    }
    out.ok = false;
    out.note = "LLM: " + why + "; no fallback";
    return out;
  }

 private:
  /// The feedback sentence plus where things stand now, for the world model.
  static std::string context(const lwm::ReplanRequest& r) {
    const lwm::Feedback& f = r.feedback;
    std::ostringstream o;
    o << "Replanning" << (f.step >= 0 ? " at step " + std::to_string(f.step) : std::string(" before execution"));
    if (f.waypoint >= 0) o << " (near waypoint " << f.waypoint << " of the previous program's output)";
    o << ". Problem (" << f.kind << "): " << f.text << " Now ee is at " << fmt_fixed(r.now.ee, 3) << ", obj at "
      << fmt_fixed(r.now.obj, 3) << ", goal at " << fmt_fixed(r.now.goal, 3) << ", gripper closure " << r.now.gripper
      << ". Rewrite generate_trajectory so that it avoids this; it will be called with this current state "
         "and must continue the task from here.";
    return o.str();
  }

  /// Nothing when the attempt gave a good program (then in `out`), else why not.
  std::optional<Failure> attempt(const lwm::ReplanRequest& r, const std::string& feedback, lwm::ReplanResult& out) {
    lwm::ProgramRequest req;
    req.task = r.task.spec();
    req.example = r.now;
    req.previous = r.program;
    req.feedback = feedback;
    lwm::WorldModelReply reply = r.world_model->propose(req);
    out.llm_calls += reply.llm_calls;
    out.cache_hits += reply.cache_hits;
    if (!reply.ok) return Failure{AttemptFailure::world_model, reply.error};
    if (r.program != nullptr && reply.program.source == r.program->source)
      return Failure{AttemptFailure::unchanged, ""};
    lwm::CompileResult compiled = r.codespace->compile(reply.program, r.task.spec());
    if (!compiled.ok()) return Failure{AttemptFailure::compile_error, compiled.feedback};
    lwm::CallResult call = compiled.fn->call(r.now);
    if (!call.ok) return Failure{AttemptFailure::call_error, call.feedback};
    if (call.waypoints.empty()) return Failure{AttemptFailure::no_waypoints, ""};
    if (check_ && r.task.physics() != nullptr && !r.task.spec().gripper_bodies.empty()) {
      if (!scene_ || task_ != &r.task) {
        scene_ = std::make_unique<lwm::GripperScene>(r.task, detour_.scene_options());
        task_ = &r.task;
      } else {
        scene_->update(r.task);
      }
      std::vector<Vec3> path{r.now.ee};
      for (const auto& w : call.waypoints) path.push_back(w.ee);
      const lwm::PathHit hit = scene_->sweep(path, detour_.options().check_step, true);
      if (hit.hit) {
        std::string with;
        for (const auto& b : hit.bodies) with += (with.empty() ? "" : ", ") + b;
        return Failure{AttemptFailure::still_collides, with + " at " + fmt_fixed(hit.tcp, 3)};
      }
    }
    out.ok = true;
    out.waypoints = std::move(call.waypoints);
    out.fn = compiled.fn;
    out.program = reply.program;
    return std::nullopt;
  }

  int attempts_;
  std::string fallback_;
  bool check_;
  lwm::replan::OmplDetour detour_;
  std::unique_ptr<lwm::GripperScene> scene_;
  const lwm::Task* task_ = nullptr;
};

}  // namespace

LWM_PLUGIN_TABLE(LlmReplanner, "replan", "llm", "1.0.0",
                 "Feedback and the previous program back to the world model for a new program; OMPL detour as fallback",
                 options_table());
