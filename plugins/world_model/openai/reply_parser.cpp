#include "reply_parser.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <regex>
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

bool defines_entry_point(const std::string& code) {
  static const std::regex named(R"((^|[^A-Za-z0-9_.:])function\s+generate_trajectory\s*\()");
  static const std::regex assigned(R"((^|[^A-Za-z0-9_.:])generate_trajectory\s*=\s*function\s*\()");
  return std::regex_search(code, named) || std::regex_search(code, assigned);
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
  static const std::regex named(R"((^|[^A-Za-z0-9_])generate_trajectory([^A-Za-z0-9_]|$))");
  return language_of(b.info) != "lua" && std::regex_search(b.body, named);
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

/// A Lua literal for a JSON value: arrays and objects become tables.
void lua_literal(const json& v, std::string& out) {
  if (v.is_array()) {
    out += "{";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out += ", ";
      lua_literal(v[i], out);
    }
    out += "}";
  } else if (v.is_object()) {
    out += "{";
    bool first = true;
    for (const auto& [k, x] : v.items()) {
      if (!first) out += ", ";
      first = false;
      out += "[" + json(k).dump() + "] = ";
      lua_literal(x, out);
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
    lua_literal(parsed, list);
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
