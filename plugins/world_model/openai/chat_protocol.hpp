#pragma once
// The chat-completions protocol as this plugin needs it: which failures to retry and how long to
// wait, the error text of a refused request, and the answer inside a successful one.
#include "http_client.hpp"

#include <optional>
#include <random>
#include <string>

namespace lwm::openai {

struct RetryPolicy {
  int max_retries = 4;       ///< retries after the first attempt
  double base_s = 0.5;       ///< first back-off delay; doubles each retry
  double max_s = 8.0;        ///< cap of the exponential delay
  double server_cap_s = 60;  ///< Retry-After values above this are ignored (back-off instead)
};

/// What to do after one attempt that did not succeed.
struct Verdict {
  bool retry = false;
  std::string why;                      ///< one line, e.g. "HTTP 429 (rate_limit_exceeded): ..."
  std::optional<double> server_delay_s;  ///< from Retry-After / retry-after-ms, if usable
};

/// Classifies a response that is not a usable HTTP 200: transport failures and timeouts, 408,
/// 409, 429 and 5xx are retried (unless x-should-retry says otherwise); other statuses and
/// out-of-quota 429s (error code "insufficient_quota") are not.
Verdict classify_failure(const HttpResponse& response);

/// The wait before retry number `retry` (0 for the first): the server's delay when it gave a
/// usable one, else min(base·2^retry, max) × (1 − 0.25·u) with u uniform in [0, 1) from `rng`.
double retry_delay(const RetryPolicy& policy, int retry, const Verdict& verdict,
                   std::mt19937_64& rng);

/// Retry-After (seconds, possibly fractional) or retry-after-ms, when within (0, cap].
std::optional<double> server_retry_delay(const HttpResponse& response, double cap_s);

/// "error.code: error.message" of an OpenAI-style error body, or the body's first characters.
std::string error_summary(const std::string& body);

/// The first choice of a chat-completions reply.
struct ChatAnswer {
  bool ok = false;
  std::string error;          ///< why the body is not a usable answer
  std::string content;        ///< choices[0].message.content
  std::string finish_reason;  ///< "stop", "length", ...
};
ChatAnswer parse_chat_answer(const std::string& body);

}  // namespace lwm::openai
