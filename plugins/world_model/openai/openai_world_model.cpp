// world_model/openai: an LLM behind any OpenAI-compatible chat-completions endpoint (OpenAI,
// DeepSeek, vLLM, llama.cpp server, Ollama) writes the program. Every exchange goes through the
// content-addressed LLM cache (lwm/llm_cache.hpp), so a run can be replayed offline.
//
// The API key is read from the environment variable named by api_key_env and only ever goes
// into the Authorization header: every text this plugin hands out (program, errors, label, cache
// files) has it replaced by "[api key]", in case an endpoint echoes it.
#include "chat_protocol.hpp"
#include "http_client.hpp"
#include "prompts.hpp"
#include "reply_parser.hpp"

#include <lwm/error.hpp>
#include <lwm/llm_cache.hpp>
#include <lwm/param_table.hpp>
#include <lwm/stage.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using nlohmann::json;

namespace lwm::openai {
namespace {

constexpr const char* kRedacted = "[api key]";

std::string strip_base_url(std::string url) {
  while (!url.empty() && url.back() == '/') url.pop_back();
  const std::string suffix = "/chat/completions";
  if (url.size() > suffix.size() && url.compare(url.size() - suffix.size(), suffix.size(), suffix) == 0)
    url.erase(url.size() - suffix.size());
  while (!url.empty() && url.back() == '/') url.pop_back();
  return url;
}

/// The URL without user:password@, for labels and messages.
std::string displayable(const std::string& url) {
  const auto scheme = url.find("://");
  if (scheme == std::string::npos) return url;
  const auto host = scheme + 3;
  const auto at = url.find('@', host);
  const auto slash = url.find('/', host);
  if (at != std::string::npos && (slash == std::string::npos || at < slash))
    return url.substr(0, host) + url.substr(at + 1);
  return url;
}

std::string first_words(const std::string& text, int words) {
  std::istringstream in(text);
  std::string w, out;
  int n = 0;
  while (n < words && in >> w) {
    out += (n++ ? " " : "") + w;
  }
  if (in >> w) out += " ...";
  return out;
}

struct Settings {
  std::string base_url;  ///< normalised: no trailing slash, no /chat/completions
  std::string model;
  std::string api_key_env;
  double temperature = 0.0;
  long max_tokens = 2048;
  long seed = 0;  ///< < 0: not sent
  double timeout_s = 120.0;
  double connect_timeout_s = 10.0;
  RetryPolicy retry;
  PromptVariant prompt = PromptVariant::terse;
  int few_shot = 2;
  LlmCacheMode cache = LlmCacheMode::read_write;
  fs::path cache_dir;
  fs::path prompts_dir, programs_dir;
};

/// The plugin's parameters as declared; read_settings() derives the Settings from them.
struct Options {
  std::string base_url, model, api_key_env;
  double temperature;
  long max_tokens, seed;
  double timeout_s;
  long max_retries;
  double retry_base_s, retry_max_s;
  std::string prompt;
  long few_shot;
  std::string cache, cache_dir, prompts, programs;
};

const ParamTable<Options>& options_table() {
  using O = Options;
  static const ParamTable<Options> t =
      ParamTable<Options>()
          .add("base_url", &O::base_url, "http://127.0.0.1:8080/v1", "",
               "endpoint root; /chat/completions is appended (OpenAI: https://api.openai.com/v1)")
          .add("model", &O::model, "default", "",
               "model name sent in each request (llama.cpp ignores it; e.g. gpt-4o, deepseek-chat)")
          .add("api_key_env", &O::api_key_env, "OPENAI_API_KEY", "",
               "NAME of the environment variable holding the API key (unset: no key is sent)")
          .add("temperature", &O::temperature, "0", "[0, 2]", "sampling temperature")
          .add("max_tokens", &O::max_tokens, "2048", "[1, 1000000]", "most tokens the model may write in one reply")
          .add("seed", &O::seed, "0", "[-1, inf)",
               "sampling seed sent to the endpoint (-1: none); also seeds the retry jitter")
          .add("timeout_s", &O::timeout_s, "120", "(0, 86400]", "limit of one HTTP request, in seconds")
          .add("max_retries", &O::max_retries, "4", "[0, 20]",
               "retries after timeouts, transport errors, 408, 409, 429 and 5xx (never other 4xx)")
          .add("retry_base_s", &O::retry_base_s, "0.5", "[0, 3600]",
               "first back-off delay in seconds; doubles per retry, jittered (Retry-After wins)")
          .add("retry_max_s", &O::retry_max_s, "8", "[0, 3600]", "cap of the exponential back-off delay, in seconds")
          .add("prompt", &O::prompt, "terse", "terse|detailed|direct",
               "prompt variant: terse, detailed (adds geometry) or direct (waypoints, no program)")
          .add("few_shot", &O::few_shot, "2", "[0, 16]",
               "how many reference programs of OTHER tasks the prompt shows as examples")
          .add("cache", &O::cache, "read-write", "off|read-write|replay-only",
               "LLM exchange cache: off, read-write, or replay-only (a miss is an error)")
          .add("cache_dir", &O::cache_dir, "results/llm-cache", "",
               "folder of the cache, one <sha256>.json per exchange (relative: to the working dir)")
          .add("prompts", &O::prompts, "", "", "folder of prompt templates; empty: <assets>/prompts")
          .add("programs", &O::programs, "", "",
               "folder of reference programs for few-shot examples; empty: <assets>/programs");
  return t;
}

Settings read_settings(const Params& p, const HostContext& host) {
  const Options o = options_table().parse(p);
  Settings s;
  s.base_url = strip_base_url(o.base_url);
  if (s.base_url.rfind("http://", 0) != 0 && s.base_url.rfind("https://", 0) != 0)
    throw ParamError("base_url", "'" + displayable(s.base_url) +
                                     "' must start with http:// or https:// (e.g. http://127.0.0.1:8080/v1)");
  s.model = o.model;
  s.api_key_env = o.api_key_env;
  s.temperature = o.temperature;
  s.max_tokens = o.max_tokens;
  s.seed = o.seed;
  s.timeout_s = o.timeout_s;
  s.connect_timeout_s = std::min(s.timeout_s, 10.0);
  s.retry.max_retries = static_cast<int>(o.max_retries);
  s.retry.base_s = o.retry_base_s;
  s.retry.max_s = o.retry_max_s;
  if (!(s.retry.max_s >= s.retry.base_s))
    throw ParamError("retry_max_s", "must be at least retry_base_s (seconds)");
  s.prompt = parse_prompt_variant(o.prompt);
  s.few_shot = static_cast<int>(o.few_shot);
  s.cache = parse_llm_cache_mode(o.cache);
  s.cache_dir = o.cache_dir;
  if (s.cache != LlmCacheMode::off && s.cache_dir.empty())
    throw ParamError("cache_dir", "is empty; name a folder or set cache=off");
  s.prompts_dir = o.prompts.empty() ? host.assets / "prompts" : fs::path(o.prompts);
  s.programs_dir = o.programs.empty() ? host.assets / "programs" : fs::path(o.programs);
  return s;
}

class OpenAiWorldModel final : public WorldModel {
 public:
  OpenAiWorldModel(const Params& p, const HostContext& host)
      : s_(read_settings(p, host)),
        prompts_(s_.prompts_dir, s_.prompt),
        cache_(s_.cache, s_.cache_dir),
        jitter_(static_cast<std::uint64_t>(s_.seed) ^ 0x6a69747465720000ull) {
    if (!s_.api_key_env.empty()) {
      if (const char* k = std::getenv(s_.api_key_env.c_str()); k != nullptr) key_ = k;
    }
  }

  std::string label() const override {
    return "openai-compatible LLM: model '" + redact(s_.model) + "' at " +
           redact(displayable(s_.base_url)) + " (prompt " + to_string(s_.prompt) +
           (s_.prompt == PromptVariant::direct ? "" : ", few-shot " + std::to_string(s_.few_shot)) +
           ")";
  }

  WorldModelReply propose(const ProgramRequest& request) override {
    std::lock_guard<std::mutex> lock(mutex_);
    WorldModelReply reply;
    try {
      reply = propose_unlocked(request);
    } catch (const std::exception& e) {
      reply.ok = false;
      reply.error = std::string("world_model/openai: internal error: ") + e.what();
    }
    reply.error = redact(reply.error);
    reply.program.source = redact(reply.program.source);
    reply.program.origin = redact(reply.program.origin);
    return reply;
  }

 private:
  std::string redact(std::string text) const {
    if (key_.size() < 4) return text;
    for (std::size_t at = text.find(key_); at != std::string::npos; at = text.find(key_, at))
      text.replace(at, key_.size(), kRedacted);
    return text;
  }

  std::vector<Message> conversation(const ProgramRequest& req) const {
    const std::vector<FewShot> shots = s_.prompt == PromptVariant::direct
                                           ? std::vector<FewShot>{}
                                           : choose_few_shot(s_.programs_dir, req.task, s_.few_shot);
    std::vector<Message> messages = prompts_.first_turn(req.task, req.example, shots);
    if (req.previous != nullptr) {
      // The replanning call: the model's previous answer, then what went wrong with it.
      std::string previous = req.previous->source;
      std::string shown;
      if (s_.prompt == PromptVariant::direct) {
        const std::string list = direct_list_of(previous);
        if (!list.empty()) previous = list;
        shown = "```lua\n" + previous + "\n```";
      } else {
        shown = "```lua\n" + previous + (previous.empty() || previous.back() != '\n' ? "\n" : "") + "```";
      }
      messages.push_back({"assistant", shown});
      const std::string feedback = req.feedback.empty() ? "(no details were given)" : req.feedback;
      messages.push_back({"user", prompts_.replan(req.task, req.example, previous, feedback)});
    }
    return messages;
  }

  WorldModelReply propose_unlocked(const ProgramRequest& req) {
    WorldModelReply reply;
    const std::vector<Message> messages = conversation(req);
    json messages_json = json::array();
    for (const Message& m : messages) messages_json.push_back({{"role", m.role}, {"content", m.content}});

    json body = {{"model", s_.model},
                 {"messages", messages_json},
                 {"temperature", s_.temperature},
                 {"max_tokens", s_.max_tokens}};
    if (s_.seed >= 0) body["seed"] = s_.seed;
    // The cache key: endpoint, model, messages and sampling parameters; never the key.
    json keyed = body;
    keyed["base_url"] = s_.base_url;
    if (s_.seed < 0) keyed["seed"] = nullptr;
    const std::string canonical = keyed.dump();  // object keys sorted, no whitespace
    const std::string key = LlmCache::key_of(canonical);

    std::string response;
    if (auto hit = cache_.lookup(key, canonical)) {
      response = *hit;
      reply.cache_hits = 1;
    } else if (s_.cache == LlmCacheMode::replay_only) {
      std::string last_user;
      for (const Message& m : messages)
        if (m.role == "user") last_user = m.content;
      const std::string damaged = describe(cache_.inspect(key, canonical), cache_.file_of(key));
      if (!damaged.empty()) {  // not a miss the user can fix by recording: say what is wrong
        reply.error = "replay-only cache: " + damaged + "; delete it and record the exchange again "
                      "with cache=read-write";
        return reply;
      }
      reply.error = "replay-only cache miss: no exchange " + key + " in " +
                    s_.cache_dir.string() + " for model '" + s_.model + "' at " +
                    displayable(s_.base_url) + "; the last user message begins \"" +
                    first_words(last_user, 12) +
                    "\" (record it first with cache=read-write, or check that model, prompt and "
                    "sampling parameters match the recorded run)";
      return reply;
    } else {
      if (s_.cache == LlmCacheMode::read_write)
        if (const std::string damaged = describe(cache_.inspect(key, canonical), cache_.file_of(key));
            !damaged.empty())
          std::fprintf(stderr, "lwm: warning: world_model/openai: %s; asking the endpoint, the reply replaces it\n",
                       damaged.c_str());
      std::string error;
      if (!exchange(body.dump(), &response, &reply.llm_calls, &error)) {
        reply.error = error;
        return reply;
      }
      if (s_.cache == LlmCacheMode::read_write) {
        try {
          cache_.store(key, canonical, redact(response));
        } catch (const std::exception& e) {
          std::fprintf(stderr, "lwm: warning: world_model/openai: %s\n", redact(e.what()).c_str());
        }
      }
    }

    const ChatAnswer answer = parse_chat_answer(response);
    if (!answer.ok) {
      reply.error = answer.error;
      return reply;
    }
    const Extracted program = s_.prompt == PromptVariant::direct
                                  ? extract_direct(answer.content, answer.finish_reason)
                                  : extract_program(answer.content, answer.finish_reason);
    if (!program.ok) {
      reply.error = program.error;
      return reply;
    }
    reply.ok = true;
    reply.program.language = program.language;
    reply.program.source = program.source;
    reply.program.origin = "openai:" + s_.model + " exchange " + key.substr(0, 16);
    return reply;
  }

  /// POSTs the request with retries; on success `response` is the body of an HTTP 200 that is
  /// JSON. Counts every request sent in `calls`.
  bool exchange(const std::string& body, std::string* response, int* calls, std::string* error) {
    HttpRequest http;
    http.url = s_.base_url + "/chat/completions";
    http.body = body;
    http.timeout_s = s_.timeout_s;
    http.connect_timeout_s = s_.connect_timeout_s;
    http.headers = {"Content-Type: application/json", "Accept: application/json"};
    if (!key_.empty()) http.headers.push_back("Authorization: Bearer " + key_);

    const std::string where = "POST " + displayable(http.url) + " (model '" + s_.model + "')";
    for (int attempt = 0;; ++attempt) {
      const HttpResponse r = http_post(http);
      ++*calls;
      if (r.transport_ok && r.status == 200) {
        if (!json::accept(r.body)) {
          *error = where + ": " + parse_chat_answer(r.body).error;
          return false;
        }
        *response = r.body;
        return true;
      }
      const Verdict v = classify_failure(r);
      const int attempts = attempt + 1;
      if (!v.retry || attempt >= s_.retry.max_retries) {
        *error = where + " failed" +
                 (attempts > 1 ? " after " + std::to_string(attempts) + " attempts" : "") + ": " +
                 v.why;
        if (!v.retry && attempt == 0 && (r.status == 401 || r.status == 403))
          *error += key_.empty() ? std::string("; no key was sent: the environment variable ") +
                                       (s_.api_key_env.empty() ? "(api_key_env is empty)"
                                                               : s_.api_key_env + " is not set")
                                 : "; the key came from the environment variable " + s_.api_key_env;
        if (v.retry) *error += " (max_retries = " + std::to_string(s_.retry.max_retries) + ")";
        return false;
      }
      const double delay = retry_delay(s_.retry, attempt, v, jitter_);
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    }
  }

  Settings s_;
  Prompts prompts_;
  LlmCache cache_;
  std::mt19937_64 jitter_;  ///< back-off jitter, seeded: the same run waits the same
  std::string key_;
  std::mutex mutex_;
};

}  // namespace
}  // namespace lwm::openai

LWM_PLUGIN_TABLE(lwm::openai::OpenAiWorldModel, "world_model", "openai", "1.0.0",
                 "An LLM behind any OpenAI-compatible chat-completions endpoint (OpenAI, DeepSeek, vLLM, "
                 "llama.cpp server, Ollama) writes the program; every exchange is cached",
                 lwm::openai::options_table());
