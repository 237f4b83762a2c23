#include "chat_protocol.hpp"

#include <lwm/text_limits.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace lwm::openai {

namespace {

using nlohmann::json;

std::string status_name(long status) {
  switch (status) {
    case 400: return "bad request";
    case 401: return "unauthorized";
    case 403: return "forbidden";
    case 404: return "not found";
    case 408: return "request timeout";
    case 409: return "conflict";
    case 413: return "request too large";
    case 422: return "unprocessable request";
    case 429: return "too many requests";
    case 500: return "internal server error";
    case 502: return "bad gateway";
    case 503: return "service unavailable";
    case 504: return "gateway timeout";
    default: return status >= 500 ? "server error" : status >= 400 ? "client error" : "unexpected status";
  }
}

/// error.code, or error.type when there is no code, of an OpenAI-style error body.
std::string error_code(const std::string& body) {
  const json j = json::parse(body, nullptr, false);
  if (!j.is_object() || !j.contains("error") || !j["error"].is_object()) return {};
  const json& e = j["error"];
  if (e.contains("code") && e["code"].is_string()) return e["code"].get<std::string>();
  if (e.contains("type") && e["type"].is_string()) return e["type"].get<std::string>();
  return {};
}

std::optional<double> parse_seconds(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string first_chars(const std::string& s, std::size_t n) {
  std::string out = s.substr(0, n);
  std::replace(out.begin(), out.end(), '\n', ' ');
  std::replace(out.begin(), out.end(), '\r', ' ');
  if (s.size() > n) out += "...";
  return out;
}

}  // namespace

std::string error_summary(const std::string& body) {
  const json j = json::parse(body, nullptr, false);
  if (j.is_object() && j.contains("error")) {
    const json& e = j["error"];
    if (e.is_string()) return first_chars(e.get<std::string>(), 300);
    if (e.is_object()) {
      std::string text;
      const std::string code = error_code(body);
      if (!code.empty()) text = code + ": ";
      if (e.contains("message") && e["message"].is_string())
        text += first_chars(e["message"].get<std::string>(), 300);
      if (!text.empty()) return text;
    }
  }
  if (body.empty()) return "(empty body)";
  return "body: " + first_chars(body, 200);
}

std::optional<double> server_retry_delay(const HttpResponse& response, double cap_s) {
  std::optional<double> t;
  if (auto it = response.headers.find("retry-after-ms"); it != response.headers.end()) {
    if (auto ms = parse_seconds(it->second)) t = *ms / 1000.0;
  }
  if (!t) {
    // Seconds only; an HTTP-date falls back to exponential back-off.
    if (auto it = response.headers.find("retry-after"); it != response.headers.end())
      t = parse_seconds(it->second);
  }
  if (t && *t >= 0.0 && *t <= cap_s) return t;
  return std::nullopt;
}

Verdict classify_failure(const HttpResponse& r) {
  Verdict v;
  if (!r.transport_ok) {
    v.retry = !r.too_large;
    v.why = r.timed_out ? "timed out: " + r.transport_error : "transport error: " + r.transport_error;
    return v;
  }
  const long s = r.status;
  v.why = "HTTP " + std::to_string(s) + " (" + status_name(s) + "): " + error_summary(r.body);
  const std::string code = error_code(r.body);
  if (s == 429 && code == "insufficient_quota") {
    v.retry = false;
    v.why += " (out of quota: not retried; check the account's plan and billing)";
    return v;
  }
  v.retry = s == 408 || s == 409 || s == 429 || s >= 500;
  if (auto it = r.headers.find("x-should-retry"); it != r.headers.end()) {
    if (it->second == "true") v.retry = true;
    if (it->second == "false") v.retry = false;
  }
  if (v.retry) v.server_delay_s = server_retry_delay(r, 60.0);
  if (s == 401 || s == 403) v.why += " (check the API key and the endpoint)";
  return v;
}

double retry_delay(const RetryPolicy& policy, int retry, const Verdict& verdict,
                   std::mt19937_64& rng) {
  if (verdict.server_delay_s && *verdict.server_delay_s <= policy.server_cap_s)
    return *verdict.server_delay_s;
  const double exponential = std::min(policy.base_s * std::ldexp(1.0, std::min(retry, 30)), policy.max_s);
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1)
  return exponential * (1.0 - 0.25 * u);
}

ChatAnswer parse_chat_answer(const std::string& body) {
  ChatAnswer a;
  if (json_nesting(body) > kMaxJsonNesting) {
    a.error = "the endpoint's reply nests JSON deeper than " + std::to_string(kMaxJsonNesting) +
              " levels (not a chat-completions reply); it begins: " + first_chars(body, 120);
    return a;
  }
  json j;
  try {
    j = json::parse(body);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 1e400
    a.error = "the endpoint's reply is not valid JSON (truncated?): " + std::string(e.what()) +
              "; it begins: " + first_chars(body, 120);
    return a;
  }
  if (!j.is_object()) {
    a.error = "the endpoint's reply is JSON but not an object; it begins: " + first_chars(body, 120);
    return a;
  }
  if (j.contains("error") && !j["error"].is_null()) {
    a.error = "the endpoint answered with an error: " + error_summary(body);
    return a;
  }
  if (!j.contains("choices") || !j["choices"].is_array() || j["choices"].empty()) {
    a.error = "the endpoint's reply has no choices (not a chat-completions reply?); it begins: " +
              first_chars(body, 120);
    return a;
  }
  const json& choice = j["choices"][0];
  if (choice.is_object() && choice.contains("finish_reason") && choice["finish_reason"].is_string())
    a.finish_reason = choice["finish_reason"].get<std::string>();
  if (!choice.is_object() || !choice.contains("message") || !choice["message"].is_object()) {
    a.error = "the endpoint's first choice has no message";
    return a;
  }
  const json& message = choice["message"];
  if (message.contains("content") && message["content"].is_string())
    a.content = message["content"].get<std::string>();
  else if (message.contains("content") && message["content"].is_array()) {
    // Content parts: concatenate the text ones.
    for (const json& part : message["content"])
      if (part.is_object() && part.contains("text") && part["text"].is_string())
        a.content += part["text"].get<std::string>();
  }
  if (a.content.find_first_not_of(" \t\r\n") == std::string::npos) {
    a.error = "the model's reply is empty";
    if (!a.finish_reason.empty()) a.error += " (finish_reason '" + a.finish_reason + "')";
    return a;
  }
  a.ok = true;
  return a;
}

}  // namespace lwm::openai
