#pragma once
// A content-addressed store of LLM exchanges, so that a run can be replayed offline, bit for bit.
//
// The key of an exchange is the SHA-256 (hex) of its request in canonical JSON (sorted keys, no
// whitespace): endpoint, model, messages and sampling parameters, never a credential. Each
// exchange is one file <dir>/<key>.json holding {"key", "request", "response"}, written
// atomically (a temporary file in the same folder, then rename), so concurrent writers and a
// crash mid-write never leave a half-written entry.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace lwm {

/// SHA-256 of `data` as 64 lowercase hexadecimal digits (FIPS 180-4).
std::string sha256_hex(std::string_view data);

enum class LlmCacheMode {
  off,         ///< every request goes to the endpoint; nothing is stored
  read_write,  ///< answer from the cache when possible, store every new exchange
  replay_only  ///< answer only from the cache; a miss is an error, the endpoint is never asked
};

/// Parses "off", "read-write" or "replay-only"; throws lwm::Error naming the valid values.
LlmCacheMode parse_llm_cache_mode(const std::string& text);
std::string to_string(LlmCacheMode mode);

/// What the cache holds for one key (LlmCache::inspect).
enum class LlmCacheEntry {
  absent,         ///< no file
  valid,          ///< an entry for this very request
  unreadable,     ///< the file exists but cannot be read
  not_json,       ///< the file is not JSON: truncated, or written by something else
  not_an_entry,   ///< JSON, but not {"key", "request", "response"}
  too_deep,       ///< JSON nested deeper than kMaxJsonNesting (lwm/text_limits.hpp): not ours
  other_request   ///< an entry, for another request (a hash collision, or a hand-edited file)
};

/// One line about a damaged entry, naming its file; "" for absent and valid.
std::string describe(LlmCacheEntry entry, const std::filesystem::path& file);

class LlmCache {
 public:
  /// `dir` is created when the first entry is stored, not before.
  LlmCache(LlmCacheMode mode, std::filesystem::path dir);

  LlmCacheMode mode() const { return mode_; }
  const std::filesystem::path& dir() const { return dir_; }

  /// The key of a request given as canonical JSON text.
  static std::string key_of(const std::string& canonical_request) {
    return sha256_hex(canonical_request);
  }
  std::filesystem::path file_of(const std::string& key) const { return dir_ / (key + ".json"); }

  /// The stored response text (JSON) for `key`, or nothing. An entry whose stored request is not
  /// `canonical_request` (a corrupt or foreign file) counts as a miss. Never throws for a missing
  /// or unreadable file.
  std::optional<std::string> lookup(const std::string& key,
                                    const std::string& canonical_request) const;

  /// Classifies the file of `key` against `canonical_request`. A damaged file is a miss for
  /// lookup(); read-write mode then asks the endpoint and store() replaces the file whole.
  LlmCacheEntry inspect(const std::string& key, const std::string& canonical_request) const;

  /// Stores one exchange (`response` must be JSON text). Throws lwm::Error when the folder or
  /// the file cannot be written, or the response nests deeper than kMaxJsonNesting. Does nothing in modes other than read-write.
  void store(const std::string& key, const std::string& canonical_request,
             const std::string& response) const;

 private:
  LlmCacheMode mode_;
  std::filesystem::path dir_;
};

}  // namespace lwm
