// Fuzz target: the replay cache reader (engine/src/llm_cache.cpp) and what world_model/openai
// does with a hit (plugins/world_model/openai/openai_world_model.cpp): the entry's response is a
// chat-completions body (parse_chat_answer) whose content is the reply (extract_program). The
// input is the cache file of one request. inspect() classifies it, lookup() answers only for a
// valid entry, and a damaged file has a one-line description naming it.
#include "fuzz_support.hpp"

#include "chat_protocol.hpp"
#include "reply_parser.hpp"

#include <lwm/llm_cache.hpp>

using namespace lwm;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The canonical request of the seed entries in tools/fuzz/corpus/llm_cache.
  static const std::string request =
      R"({"endpoint":"http://127.0.0.1:1/v1/chat/completions","messages":[{"content":"Write generate_trajectory.","role":"user"}],"model":"m","temperature":0})";
  static const std::string key = LlmCache::key_of(request);
  static const LlmCache cache(LlmCacheMode::replay_only, fuzz::scratch() / "llm-cache");
  static const bool made = std::filesystem::create_directories(cache.dir());
  (void)made;
  fuzz::write_input(cache.file_of(key), data, size);

  const LlmCacheEntry entry = cache.inspect(key, request);
  const std::optional<std::string> hit = cache.lookup(key, request);
  fuzz::require(hit.has_value() == (entry == LlmCacheEntry::valid), "a hit exactly for a valid entry");
  const std::string why = describe(entry, cache.file_of(key));
  fuzz::require(why.empty() == (entry == LlmCacheEntry::valid),
                "a damaged entry is described, a valid one is not");
  fuzz::require(why.find('\n') == std::string::npos, "one line");
  if (!hit) return 0;
  const openai::ChatAnswer answer = openai::parse_chat_answer(*hit);
  fuzz::require(answer.ok != !answer.error.empty(), "an answer or a reason, not both");
  if (answer.ok) {
    const openai::Extracted program = openai::extract_program(answer.content, answer.finish_reason);
    fuzz::require(program.ok != !program.error.empty(), "a program or a reason, not both");
  }
  return 0;
}
