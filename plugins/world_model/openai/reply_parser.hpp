#pragma once
// From the model's reply text to a program: the Lua code in a fenced block (or the bare reply),
// or, for the "direct" prompt, a waypoint list (Lua table literal or JSON) wrapped into a
// generate_trajectory that returns it, so the same code space validates and runs both.
#include <string>

namespace lwm::openai {

struct Extracted {
  bool ok = false;
  std::string language = "lua";  ///< from the fence's info string ("lua" when none)
  std::string source;
  std::string error;  ///< why there is no program
};

/// The first fenced block (```lua, ``` or ~~~) that defines generate_trajectory; the whole reply
/// when it has no fences and defines it. `finish_reason` "length" without a complete block is an
/// error that names max_tokens.
Extracted extract_program(const std::string& reply, const std::string& finish_reason);

/// The waypoint list of a "direct" reply, wrapped into a Lua program.
Extracted extract_direct(const std::string& reply, const std::string& finish_reason);

/// The list a wrapped direct program returns (for the replanning prompt), or "" if `source` was
/// not made by extract_direct.
std::string direct_list_of(const std::string& source);

}  // namespace lwm::openai
