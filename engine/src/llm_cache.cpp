#include <lwm/error.hpp>
#include <lwm/llm_cache.hpp>
#include <lwm/text_limits.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

namespace lwm {

namespace {

// SHA-256 as in FIPS 180-4 §6.2: 64 rounds over 512-bit blocks, big-endian words.
constexpr std::array<std::uint32_t, 64> kRound = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

constexpr std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

void compress(std::array<std::uint32_t, 8>& h, const unsigned char* block) {
  std::uint32_t w[64];
  for (int i = 0; i < 16; ++i)
    w[i] = (std::uint32_t(block[4 * i]) << 24) | (std::uint32_t(block[4 * i + 1]) << 16) |
           (std::uint32_t(block[4 * i + 2]) << 8) | std::uint32_t(block[4 * i + 3]);
  for (int i = 16; i < 64; ++i) {
    const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
    const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
    w[i] = w[i - 16] + s0 + w[i - 7] + s1;
  }
  std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], k = h[7];
  for (int i = 0; i < 64; ++i) {
    const std::uint32_t big1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
    const std::uint32_t choose = (e & f) ^ (~e & g);
    const std::uint32_t t1 = k + big1 + choose + kRound[i] + w[i];
    const std::uint32_t big0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
    const std::uint32_t majority = (a & b) ^ (a & c) ^ (b & c);
    const std::uint32_t t2 = big0 + majority;
    k = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  h[0] += a;
  h[1] += b;
  h[2] += c;
  h[3] += d;
  h[4] += e;
  h[5] += f;
  h[6] += g;
  h[7] += k;
}

std::string read_file(const std::filesystem::path& p, bool* ok) {
  std::ifstream in(p, std::ios::binary);
  *ok = static_cast<bool>(in);
  if (!*ok) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string sha256_hex(std::string_view data) {
  std::array<std::uint32_t, 8> h = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const std::size_t n = data.size();
  std::size_t done = 0;
  for (; done + 64 <= n; done += 64) compress(h, bytes + done);
  // Padding: 0x80, zeros, then the message length in bits as a 64-bit big-endian number.
  unsigned char tail[128] = {};
  const std::size_t rest = n - done;
  for (std::size_t i = 0; i < rest; ++i) tail[i] = bytes[done + i];
  tail[rest] = 0x80;
  const std::size_t tail_len = rest + 1 + 8 <= 64 ? 64 : 128;
  const std::uint64_t bits = static_cast<std::uint64_t>(n) * 8u;
  for (int i = 0; i < 8; ++i) tail[tail_len - 1 - i] = static_cast<unsigned char>(bits >> (8 * i));
  for (std::size_t off = 0; off < tail_len; off += 64) compress(h, tail + off);

  static const char* const kHex = "0123456789abcdef";
  std::string out(64, '0');
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) out[8 * i + j] = kHex[(h[i] >> (28 - 4 * j)) & 0xf];
  return out;
}

LlmCacheMode parse_llm_cache_mode(const std::string& text) {
  if (text == "off") return LlmCacheMode::off;
  if (text == "read-write") return LlmCacheMode::read_write;
  if (text == "replay-only") return LlmCacheMode::replay_only;
  throw Error("LLM cache mode '" + text + "' is not one of: off, read-write, replay-only");
}

std::string to_string(LlmCacheMode mode) {
  switch (mode) {
    case LlmCacheMode::off: return "off";
    case LlmCacheMode::read_write: return "read-write";
    case LlmCacheMode::replay_only: return "replay-only";
  }
  return "?";
}

LlmCache::LlmCache(LlmCacheMode mode, std::filesystem::path dir)
    : mode_(mode), dir_(std::move(dir)) {}

namespace {

/// The entry's response text when it is a valid entry for `canonical_request`.
LlmCacheEntry classify(const std::filesystem::path& file, const std::string& canonical_request,
                       std::string* response) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return LlmCacheEntry::absent;
  bool ok = false;
  const std::string text = read_file(file, &ok);
  if (!ok) return LlmCacheEntry::unreadable;
  // Checked before parsing: dump() below recurses once per level.
  if (json_nesting(text) > kMaxJsonNesting) return LlmCacheEntry::too_deep;
  const nlohmann::json entry = nlohmann::json::parse(text, nullptr, false);
  if (entry.is_discarded()) return LlmCacheEntry::not_json;
  if (!entry.is_object() || !entry.contains("request") || !entry.contains("response"))
    return LlmCacheEntry::not_an_entry;
  if (entry["request"].dump() != canonical_request) return LlmCacheEntry::other_request;
  if (response != nullptr) *response = entry["response"].dump();
  return LlmCacheEntry::valid;
}

}  // namespace

std::string describe(LlmCacheEntry entry, const std::filesystem::path& file) {
  switch (entry) {
    case LlmCacheEntry::absent:
    case LlmCacheEntry::valid: return "";
    case LlmCacheEntry::unreadable: return "the cache file " + file.string() + " exists but cannot be read";
    case LlmCacheEntry::not_json:
      return "the cache file " + file.string() + " is not JSON (truncated or damaged)";
    case LlmCacheEntry::not_an_entry:
      return "the cache file " + file.string() + " is JSON but not a cache entry {key, request, response}";
    case LlmCacheEntry::too_deep:
      return "the cache file " + file.string() + " nests its JSON deeper than " +
             std::to_string(kMaxJsonNesting) + " levels (not an entry lwm wrote)";
    case LlmCacheEntry::other_request:
      return "the cache file " + file.string() + " holds the exchange of another request";
  }
  return "";
}

LlmCacheEntry LlmCache::inspect(const std::string& key, const std::string& canonical_request) const {
  return classify(file_of(key), canonical_request, nullptr);
}

std::optional<std::string> LlmCache::lookup(const std::string& key,
                                            const std::string& canonical_request) const {
  if (mode_ == LlmCacheMode::off) return std::nullopt;
  std::string response;
  if (classify(file_of(key), canonical_request, &response) != LlmCacheEntry::valid) return std::nullopt;
  return response;
}

void LlmCache::store(const std::string& key, const std::string& canonical_request,
                     const std::string& response) const {
  if (mode_ != LlmCacheMode::read_write) return;
  if (json_nesting(response) > kMaxJsonNesting)
    throw Error("LLM cache: exchange " + key + " is not stored: its response nests JSON deeper than " +
                std::to_string(kMaxJsonNesting) + " levels");
  nlohmann::json entry;
  try {
    entry["key"] = key;
    entry["request"] = nlohmann::json::parse(canonical_request);
    entry["response"] = nlohmann::json::parse(response);
  } catch (const std::exception& e) {
    throw Error("LLM cache: exchange " + key + " is not JSON: " + e.what());
  }
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw Error("LLM cache: cannot create folder " + dir_.string() + ": " + ec.message());

  // A temporary name unique to this process and call, in the same folder so rename is atomic.
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path tmp =
      dir_ / ("." + key + ".tmp." + std::to_string(::getpid()) + "." +
              std::to_string(counter.fetch_add(1)));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << entry.dump(1) << '\n';
    out.close();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      throw Error("LLM cache: cannot write " + tmp.string());
    }
  }
  std::filesystem::rename(tmp, file_of(key), ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Error("LLM cache: cannot rename " + tmp.string() + " to " + file_of(key).string() +
                ": " + ec.message());
  }
}

}  // namespace lwm
