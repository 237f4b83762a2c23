#pragma once
// Bounds for texts that come from programs (their errors and prints, and every feedback sentence
// built from them): a hostile program must not be able to fill result files, the console or an
// LLM request. A capped text ends with a visible marker that says how much was cut, and is valid
// UTF-8 (result files and LLM requests are JSON, which needs it).
#include <cstddef>
#include <string>
#include <string_view>

namespace lwm {

/// Most bytes of feedback one program call or compile hands out (error, traceback, prints).
constexpr std::size_t kMaxFeedbackBytes = 16u << 10;
/// Most bytes of a replanner's note kept in an episode record.
constexpr std::size_t kMaxNoteBytes = 4u << 10;
/// Deepest nesting of arrays and objects accepted in JSON from outside (an endpoint's reply, a
/// cache file, a waypoint list). nlohmann::json parses iteratively but dumps recursively, so a
/// text nested a million levels deep would overflow the stack; chat replies and cache entries
/// nest about six levels.
constexpr std::size_t kMaxJsonNesting = 128;

namespace text_detail {

/// Length of the valid UTF-8 sequence starting at s[i], or 0 when the byte there starts none.
inline std::size_t utf8_sequence(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // no overlong forms
    if (c == 0xED) hi = 0x9F;  // no surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

}  // namespace text_detail

/// The marker that ends a text cut by capped_text().
inline std::string truncation_marker(std::size_t cut_bytes) {
  return " [... " + std::to_string(cut_bytes) + " more bytes truncated]";
}

/// `text` as valid UTF-8 (each byte that starts no valid sequence becomes '?', so the length
/// stays the same) and at most `max_bytes` long: a longer text keeps its head, cut on a character
/// boundary, and ends with truncation_marker(). A `max_bytes` smaller than the marker itself
/// gives just the marker.
inline std::string capped_text(std::string_view text, std::size_t max_bytes) {
  // The clean head of `text` that is at most `limit` bytes long.
  const auto clean_head = [text](std::size_t limit) {
    std::string out;
    out.reserve(limit < text.size() ? limit : text.size());
    std::size_t i = 0;
    while (i < text.size()) {
      const std::size_t n = text_detail::utf8_sequence(text, i);
      const std::size_t step = n == 0 ? 1 : n;
      if (i + step > limit) break;
      if (n == 0) out += '?';
      else out.append(text.data() + i, n);
      i += step;
    }
    return out;  // out.size() bytes of `text` stand behind it
  };
  if (text.size() <= max_bytes) return clean_head(text.size());
  const std::size_t marker = truncation_marker(text.size()).size();  // the longest it can be
  std::string out = clean_head(max_bytes > marker ? max_bytes - marker : 0);
  out += truncation_marker(text.size() - out.size());
  return out;
}

/// The deepest nesting of '[' and '{' in `text`, outside JSON strings. Linear, never recursive;
/// for a text that is not JSON it still bounds what a parser could build from it.
inline std::size_t json_nesting(std::string_view text) {
  std::size_t depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) deepest = depth;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

/// capped_text() in place.
inline void cap_text(std::string& text, std::size_t max_bytes) {
  text = capped_text(text, max_bytes);
}

}  // namespace lwm
