#pragma once
// Prompt templates (assets/prompts/*.txt) and the conversation built from them.
//
// A template is plain text with {{placeholder}}s; every placeholder a template uses must be one
// this module knows for that template (an unknown one is a configure-time error naming the file).
// Files per variant:
//   system.txt / system_direct.txt      the system message (code variants / direct)
//   task_terse.txt, task_detailed.txt,  the first user message
//   task_direct.txt
//   few_shot.txt                        one reference program of another task (code variants)
//   replan.txt / replan_direct.txt      the user message that carries the feedback
#include <lwm/state.hpp>
#include <lwm/task.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace lwm::openai {

struct Message {
  std::string role;  ///< "system", "user", "assistant"
  std::string content;
};

enum class PromptVariant { terse, detailed, direct };
PromptVariant parse_prompt_variant(const std::string& text);  ///< throws lwm::Error
std::string to_string(PromptVariant v);

/// A reference program of another task, shown as an example.
struct FewShot {
  std::string task;  ///< "family/name"
  std::string source;
};

/// Up to `count` reference programs from `<programs>/<family>/<name>.lua`, never the task's own
/// (nor, for a `<base>-dynamic` task, the base's: lwm::base_task_name): the task's family first,
/// then the other families, each sorted by name.
std::vector<FewShot> choose_few_shot(const std::filesystem::path& programs, const TaskSpec& task,
                                     int count);

class Prompts {
 public:
  /// Loads and checks the templates of `variant` from `dir`; throws lwm::Error naming the file.
  Prompts(const std::filesystem::path& dir, PromptVariant variant);

  /// System message and first user message.
  std::vector<Message> first_turn(const TaskSpec& task, const State& example,
                                  const std::vector<FewShot>& examples) const;
  /// The user message that hands the feedback (and optionally the previous program) back.
  std::string replan(const TaskSpec& task, const State& example, const std::string& previous,
                     const std::string& feedback) const;

  PromptVariant variant() const { return variant_; }

 private:
  using Values = std::map<std::string, std::string>;
  Values task_values(const TaskSpec& task, const State& example) const;

  PromptVariant variant_;
  std::string system_, task_, few_shot_, replan_;
};

}  // namespace lwm::openai
