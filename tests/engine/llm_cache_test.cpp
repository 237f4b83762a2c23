// The LLM cache: SHA-256 against published vectors (FIPS 180-4 examples, NIST CAVP-style
// lengths around the padding boundaries), content addressing, atomic files and the three modes.
#include <lwm/error.hpp>
#include <lwm/llm_cache.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  static const lwm_test::TempDir root("lwm-llm-cache-test");
  fs::path d = root.path() / name;
  fs::remove_all(d);
  return d;
}

const std::string kRequest =
    nlohmann::json{{"model", "m"}, {"messages", {{{"role", "user"}, {"content", "hi"}}}}, {"seed", 0}}.dump();
const std::string kResponse = R"({"choices":[{"message":{"role":"assistant","content":"hello"}}]})";

}  // namespace

TEST(Sha256, KnownVectors) {
  EXPECT_EQ(lwm::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(lwm::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(lwm::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(lwm::sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  EXPECT_EQ(lwm::sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_EQ(lwm::sha256_hex("The quick brown fox jumps over the lazy dog"),
            "d7a8fbb307d7809469ca9abcb0082e4f8d5651e46d3cdb762d02d0bf37c9e592");
}

TEST(Sha256, PaddingBoundaries) {
  // One or two final blocks depending on whether the length fits after the 0x80 byte.
  const std::pair<std::size_t, const char*> cases[] = {
      {55, "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318"},
      {56, "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a"},
      {63, "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34"},
      {64, "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"},
      {65, "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0"},
      {119, "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb"},
      {120, "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c"},
      {127, "c57e9278af78fa3cab38667bef4ce29d783787a2f731d4e12200270f0c32320a"},
      {128, "6836cf13bac400e9105071cd6af47084dfacad4e5e302c94bfed24e013afb73e"}};
  for (const auto& [n, hex] : cases) EXPECT_EQ(lwm::sha256_hex(std::string(n, 'a')), hex) << n;
  std::string all_bytes;
  for (int i = 0; i < 256; ++i) all_bytes += static_cast<char>(i);
  EXPECT_EQ(lwm::sha256_hex(all_bytes), "40aff2e9d2d8922e47afd4648e6967497158785fbd1da870e7110266bf944880");
}

TEST(LlmCache, ModesParseAndPrint) {
  EXPECT_EQ(lwm::parse_llm_cache_mode("off"), lwm::LlmCacheMode::off);
  EXPECT_EQ(lwm::parse_llm_cache_mode("read-write"), lwm::LlmCacheMode::read_write);
  EXPECT_EQ(lwm::parse_llm_cache_mode("replay-only"), lwm::LlmCacheMode::replay_only);
  EXPECT_EQ(lwm::to_string(lwm::LlmCacheMode::replay_only), "replay-only");
  try {
    lwm::parse_llm_cache_mode("replay");
    ADD_FAILURE();
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("off, read-write, replay-only"), std::string::npos) << e.what();
  }
}

TEST(LlmCache, StoresOneFilePerExchangeAndFindsItAgain) {
  const fs::path dir = temp_dir("rw");
  lwm::LlmCache cache(lwm::LlmCacheMode::read_write, dir);
  const std::string key = lwm::LlmCache::key_of(kRequest);
  EXPECT_EQ(key, lwm::sha256_hex(kRequest));
  EXPECT_FALSE(cache.lookup(key, kRequest));
  EXPECT_FALSE(fs::exists(dir));  // created on the first store, not before
  cache.store(key, kRequest, kResponse);
  ASSERT_TRUE(fs::exists(cache.file_of(key)));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string(), key + ".json");  // no temporary file left behind
    ++files;
  }
  EXPECT_EQ(files, 1);
  auto hit = cache.lookup(key, kRequest);
  ASSERT_TRUE(hit);
  EXPECT_EQ(nlohmann::json::parse(*hit), nlohmann::json::parse(kResponse));
  // Storing the same exchange again replaces the file atomically.
  cache.store(key, kRequest, kResponse);
  EXPECT_TRUE(cache.lookup(key, kRequest));
  // Replay-only reads what read-write wrote, and never writes.
  lwm::LlmCache replay(lwm::LlmCacheMode::replay_only, dir);
  EXPECT_TRUE(replay.lookup(key, kRequest));
  const std::string other = nlohmann::json{{"model", "m2"}}.dump();
  replay.store(lwm::LlmCache::key_of(other), other, kResponse);
  EXPECT_FALSE(fs::exists(replay.file_of(lwm::LlmCache::key_of(other))));
}

TEST(LlmCache, AnEntryForAnotherRequestOrACorruptFileIsAMiss) {
  const fs::path dir = temp_dir("corrupt");
  lwm::LlmCache cache(lwm::LlmCacheMode::read_write, dir);
  const std::string key = lwm::LlmCache::key_of(kRequest);
  const std::string other = nlohmann::json{{"model", "other"}}.dump();
  cache.store(key, other, kResponse);  // filed under the wrong key
  EXPECT_FALSE(cache.lookup(key, kRequest));
  std::ofstream(cache.file_of(key)) << "{\"key\": \"trunc";
  EXPECT_FALSE(cache.lookup(key, kRequest));
}

TEST(LlmCache, InspectTellsADamagedEntryFromAMissAndStoreRepairsIt) {
  const fs::path dir = temp_dir("inspect");
  lwm::LlmCache cache(lwm::LlmCacheMode::read_write, dir);
  const std::string key = lwm::LlmCache::key_of(kRequest);
  const fs::path file = cache.file_of(key);
  EXPECT_EQ(cache.inspect(key, kRequest), lwm::LlmCacheEntry::absent);
  EXPECT_EQ(lwm::describe(lwm::LlmCacheEntry::absent, file), "");
  cache.store(key, kRequest, kResponse);
  EXPECT_EQ(cache.inspect(key, kRequest), lwm::LlmCacheEntry::valid);
  const std::string whole = [&] {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  std::ofstream(file, std::ios::trunc) << whole.substr(0, whole.size() / 2);  // cut off mid-write elsewhere
  EXPECT_EQ(cache.inspect(key, kRequest), lwm::LlmCacheEntry::not_json);
  EXPECT_FALSE(cache.lookup(key, kRequest));
  EXPECT_NE(lwm::describe(lwm::LlmCacheEntry::not_json, file).find(file.string() + " is not JSON"), std::string::npos);
  std::ofstream(file, std::ios::trunc) << "<html>502 Bad Gateway</html>";
  EXPECT_EQ(cache.inspect(key, kRequest), lwm::LlmCacheEntry::not_json);
  std::ofstream(file, std::ios::trunc) << "[1, 2, 3]";
  EXPECT_EQ(cache.inspect(key, kRequest), lwm::LlmCacheEntry::not_an_entry);
  cache.store(key, kRequest, kResponse);  // read-write: the next exchange replaces the file whole
  EXPECT_EQ(cache.inspect(key, kRequest), lwm::LlmCacheEntry::valid);
  EXPECT_EQ(*cache.lookup(key, kRequest), nlohmann::json::parse(kResponse).dump());
}

TEST(LlmCache, OffNeitherReadsNorWrites) {
  const fs::path dir = temp_dir("off");
  lwm::LlmCache rw(lwm::LlmCacheMode::read_write, dir);
  const std::string key = lwm::LlmCache::key_of(kRequest);
  rw.store(key, kRequest, kResponse);
  lwm::LlmCache off(lwm::LlmCacheMode::off, dir);
  EXPECT_FALSE(off.lookup(key, kRequest));
  fs::remove_all(dir);
  off.store(key, kRequest, kResponse);
  EXPECT_FALSE(fs::exists(dir));
}

TEST(LlmCache, UnwritableFolderIsAClearError) {
  const fs::path file = temp_dir("blocker");
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "a file where the folder should be";
  lwm::LlmCache cache(lwm::LlmCacheMode::read_write, file / "sub");
  try {
    cache.store(lwm::LlmCache::key_of(kRequest), kRequest, kResponse);
    ADD_FAILURE();
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create folder"), std::string::npos) << e.what();
  }
}

// Found while writing tools/fuzz/llm_cache_fuzz.cpp: nlohmann::json dumps recursively, so a cache
// file (or an endpoint's reply about to be stored) nested a million levels deep overflowed the
// stack in inspect(), lookup() and store(). Such a file is now classified before it is parsed.
TEST(LlmCache, AFileNestedAMillionLevelsDeepIsRefusedNotACrash) {
  const fs::path dir = temp_dir("deep");
  lwm::LlmCache cache(lwm::LlmCacheMode::read_write, dir);
  const std::string key = lwm::LlmCache::key_of(kRequest);
  const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
  fs::create_directories(dir);
  std::ofstream(cache.file_of(key)) << R"({"key": "k", "request": )" << deep << R"(, "response": 1})";
  EXPECT_EQ(cache.inspect(key, kRequest), lwm::LlmCacheEntry::too_deep);
  EXPECT_FALSE(cache.lookup(key, kRequest));
  const std::string why = lwm::describe(lwm::LlmCacheEntry::too_deep, cache.file_of(key));
  EXPECT_NE(why.find(cache.file_of(key).string() + " nests its JSON deeper than 128 levels"), std::string::npos)
      << why;
  // 128 levels are still an entry; strings full of brackets do not count.
  const std::string ok_response = std::string(120, '[') + "\"[[[[{{{{\"" + std::string(120, ']');
  cache.store(key, kRequest, ok_response);
  EXPECT_EQ(cache.inspect(key, kRequest), lwm::LlmCacheEntry::valid);

  fs::remove(cache.file_of(key));
  try {
    cache.store(key, kRequest, deep);
    ADD_FAILURE() << "a reply nested a million levels deep was stored";
  } catch (const lwm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("nests JSON deeper than 128 levels"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(cache.file_of(key)));
}
