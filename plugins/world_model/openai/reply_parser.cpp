#include "reply_parser.hpp"

#include <lwm/text_limits.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string_view>
#include <sstream>
#include <vector>

namespace lwm::openai {

namespace {

using nlohmann::json;

constexpr const char* kListBegin = "-- begin waypoint list";
constexpr const char* kListEnd = "-- end waypoint list";

struct Block {
  std::string info;  ///< language tag, lower case
  std::string body;
  bool closed = false;
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

/// A fence line: at most three spaces of indentation, then ``` or ~~~ (or longer runs).
bool fence_of(const std::string& line, char* ch, std::size_t* len, std::string* info) {
  std::size_t i = 0;
  while (i < line.size() && i < 3 && line[i] == ' ') ++i;
  if (i >= line.size() || (line[i] != '`' && line[i] != '~')) return false;
  const char c = line[i];
  std::size_t n = 0;
  while (i + n < line.size() && line[i + n] == c) ++n;
  if (n < 3) return false;
  *ch = c;
  *len = n;
  *info = trim(line.substr(i + n));
  return true;
}

std::vector<Block> fenced_blocks(const std::string& text) {
  std::vector<Block> blocks;
  std::istringstream in(text);
  std::string line;
  bool inside = false;
  char open_ch = 0;
  std::size_t open_len = 0;
  Block current;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    char ch = 0;
    std::size_t len = 0;
    std::string info;
    const bool fence = fence_of(line, &ch, &len, &info);
    if (!inside) {
      if (fence) {
        inside = true;
        open_ch = ch;
        open_len = len;
        current = Block{};
        // "```lua {title=x}" -> "lua"
        current.info = lower(info.substr(0, info.find_first_of(" \t{")));
      }
    } else if (fence && ch == open_ch && len >= open_len && info.empty()) {
      current.closed = true;
      blocks.push_back(current);
      inside = false;
    } else {
      current.body += line;
      current.body += '\n';
    }
  }
  if (inside) blocks.push_back(current);  // unclosed: the reply was probably cut off
  return blocks;
}

// The entry point is found by scanning, not with std::regex: libstdc++'s regex engine recurses
// once per character of a repetition such as \s*, so a reply with a long run of spaces after
// "function" overflowed the stack (tests/plugins/openai_reply_parser_test.cpp).
constexpr std::string_view kEntry = "generate_trajectory";

bool identifier_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}
bool space_char(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

/// Position after the spaces from `i` on.
std::size_t skip_spaces(const std::string& s, std::size_t i) {
  while (i < s.size() && space_char(s[i])) ++i;
  return i;
}

/// Whether `word` starts at `i`.
bool word_at(const std::string& s, std::size_t i, std::string_view word) {
  return s.compare(i, word.size(), word) == 0;
}

/// Whether the name starting at `at` stands alone: not part of a longer name, a field (t.x) or a
/// method (t:x).
bool free_start(const std::string& s, std::size_t at) {
  return at == 0 || (!identifier_char(s[at - 1]) && s[at - 1] != '.' && s[at - 1] != ':');
}

/// "function generate_trajectory (" or "generate_trajectory = function (", the name standing
/// alone, any spaces between the parts (at least one after "function").
bool defines_entry_point(const std::string& code) {
  for (std::size_t at = code.find(kEntry); at != std::string::npos; at = code.find(kEntry, at + 1)) {
    const std::size_t after = skip_spaces(code, at + kEntry.size());
    // function generate_trajectory(
    std::size_t before = at;
    while (before > 0 && space_char(code[before - 1])) --before;
    if (before < at && before >= 8 && word_at(code, before - 8, "function") &&
        free_start(code, before - 8) && after < code.size() && code[after] == '(')
      return true;
    // generate_trajectory = function(
    if (free_start(code, at) && after < code.size() && code[after] == '=') {
      const std::size_t f = skip_spaces(code, after + 1);
      if (word_at(code, f, "function")) {
        const std::size_t paren = skip_spaces(code, f + 8);
        if (paren < code.size() && code[paren] == '(') return true;
      }
    }
  }
  return false;
}

/// Whether the code names generate_trajectory as a whole word.
bool names_entry_point(const std::string& code) {
  for (std::size_t at = code.find(kEntry); at != std::string::npos; at = code.find(kEntry, at + 1)) {
    const std::size_t end = at + kEntry.size();
    if ((at == 0 || !identifier_char(code[at - 1])) && (end == code.size() || !identifier_char(code[end])))
      return true;
  }
  return false;
}

std::string language_of(const std::string& info) {
  if (info.empty() || info == "lua" || info == "lua5.4" || info == "luau") return "lua";
  return info;
}

/// Whether a block is the program: in Lua, it defines generate_trajectory; in a block tagged
/// with another language (```python: def generate_trajectory(...)), it defines or names the
/// function in any syntax, so that the code space, not the extractor, answers, saying which
/// language it runs.
bool is_program(const Block& b) {
  if (defines_entry_point(b.body)) return true;
  return language_of(b.info) != "lua" && names_entry_point(b.body);
}

std::string first_words(const std::string& text, std::size_t chars) {
  std::string t = trim(text).substr(0, chars);
  std::replace(t.begin(), t.end(), '\n', ' ');
  if (trim(text).size() > chars) t += "...";
  return t;
}

std::string cut_off_error(const std::string& what) {
  return "the reply was cut off (finish_reason 'length') before " + what +
         " was complete: raise max_tokens or ask for a shorter program";
}

/// A Lua literal for a JSON value: arrays and objects become tables. False (and `out` unusable)
/// when the value nests deeper than kMaxJsonNesting: each level is a call.
bool lua_literal(const json& v, std::string& out, std::size_t depth = 0) {
  if (v.is_array() || v.is_object()) {
    if (++depth > kMaxJsonNesting) return false;
    out += "{";
    bool first = true;
    for (const auto& [k, x] : v.items()) {
      if (!first) out += ", ";
      first = false;
      if (v.is_object()) out += "[" + json(k).dump() + "] = ";
      if (!lua_literal(x, out, depth)) return false;
    }
    out += "}";
  } else if (v.is_number_float()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
    out += buf;
  } else if (v.is_number()) {
    out += v.dump();
  } else if (v.is_boolean()) {
    out += v.get<bool>() ? "true" : "false";
  } else if (v.is_string()) {
    // JSON string escapes other than \uXXXX are valid Lua; strings are never valid waypoint
    // values anyway, so a lossy rendering is enough for the code space's feedback.
    std::string s;
    for (char c : v.get<std::string>()) {
      if (c == '"' || c == '\\') s += '\\';
      if (c == '\n') { s += "\\n"; continue; }
      s += c;
    }
    out += "\"" + s + "\"";
  } else {
    out += "nil";
  }
  return true;
}

/// The first balanced {...} in Lua text, skipping strings and comments; "" when none.
std::string first_lua_table(const std::string& t) {
  std::size_t start = std::string::npos;
  int depth = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '-' && i + 1 < t.size() && t[i + 1] == '-') {  // comment to end of line
      while (i < t.size() && t[i] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      for (++i; i < t.size() && t[i] != c; ++i)
        if (t[i] == '\\') ++i;
      continue;
    }
    if (c == '{') {
      if (depth++ == 0) start = i;
    } else if (c == '}' && depth > 0) {
      if (--depth == 0) return t.substr(start, i - start + 1);
    }
  }
  return {};
}

}  // namespace

Extracted extract_program(const std::string& reply, const std::string& finish_reason) {
  Extracted e;
  const std::vector<Block> blocks = fenced_blocks(reply);
  for (const Block& b : blocks) {
    if (b.closed && is_program(b)) {
      e.ok = true;
      e.language = language_of(b.info);
      e.source = b.body;
      return e;
    }
  }
  if (finish_reason == "length") {
    e.error = cut_off_error("the program");
    return e;
  }
  for (const Block& b : blocks) {
    if (!b.closed && is_program(b)) {  // an unclosed last fence: take what is there
      e.ok = true;
      e.language = language_of(b.info);
      e.source = b.body;
      return e;
    }
  }
  if (blocks.empty() && defines_entry_point(reply)) {
    e.ok = true;
    e.source = reply;
    return e;
  }
  if (!blocks.empty()) {
    e.error = "the reply has " + std::to_string(blocks.size()) + " code block" +
              (blocks.size() == 1 ? "" : "s") +
              " but none defines function generate_trajectory(init_obj, goal, init_ee, "
              "init_gripper); the first begins: " + first_words(blocks.front().body, 80);
    return e;
  }
  e.error = "the reply contains no program (no ```lua block defining generate_trajectory); it "
            "begins: " + first_words(reply, 120);
  return e;
}

Extracted extract_direct(const std::string& reply, const std::string& finish_reason) {
  Extracted e;
  std::string text = reply;
  const std::vector<Block> blocks = fenced_blocks(reply);
  for (const Block& b : blocks) {
    if (b.closed) {
      text = b.body;
      break;
    }
  }
  std::string list;
  // JSON first: the whole text, then the outermost [...] inside prose.
  json parsed = json::parse(trim(text), nullptr, false);
  if (parsed.is_discarded()) {
    const auto a = text.find('['), b = text.rfind(']');
    if (a != std::string::npos && b != std::string::npos && b > a)
      parsed = json::parse(text.substr(a, b - a + 1), nullptr, false);
  }
  // {"waypoints": [...]}: the one array inside a one-key object.
  if (parsed.is_object() && parsed.size() == 1 && parsed.begin()->is_array()) {
    json inner = *parsed.begin();
    parsed = inner;
  }
  if (!parsed.is_discarded() && (parsed.is_array() || parsed.is_object())) {
    if (!lua_literal(parsed, list)) {
      e.error = "the reply's waypoint list nests deeper than " + std::to_string(kMaxJsonNesting) +
                " levels; a list of waypoints [[x, y, z], [x, y, z], [x, y, z], gripper] nests 3";
      return e;
    }
  } else {
    list = first_lua_table(text);
  }
  if (list.empty()) {
    e.error = finish_reason == "length"
                  ? cut_off_error("the waypoint list")
                  : "the reply contains no waypoint list (a Lua table { {...}, ... } or a JSON "
                    "array); it begins: " + first_words(reply, 120);
    return e;
  }
  e.ok = true;
  e.source =
      "-- The model wrote this waypoint list directly (prompt \"direct\": no program); "
      "world_model/openai\n-- wrapped it so that the code space validates and runs it. It "
      "ignores the initial state.\nfunction generate_trajectory(init_obj, goal, init_ee, "
      "init_gripper)\n  return\n" + std::string(kListBegin) + "\n" + list + "\n" + kListEnd +
      "\nend\n";
  return e;
}

std::string direct_list_of(const std::string& source) {
  const auto a = source.find(kListBegin);
  const auto b = source.rfind(kListEnd);
  if (a == std::string::npos || b == std::string::npos || b <= a) return {};
  const std::size_t from = a + std::string(kListBegin).size();
  return trim(source.substr(from, b - from));
}

}  // namespace lwm::openai
