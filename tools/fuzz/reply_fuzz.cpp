// Fuzz target: the LLM reply parser (plugins/world_model/openai/reply_parser.cpp). The first byte
// picks the finish reason; the rest is the model's reply text, given to extract_program and to
// extract_direct (the "direct" prompt's waypoint lists, Lua or JSON). Neither may throw.
#include "fuzz_support.hpp"

#include "reply_parser.hpp"

using namespace lwm::openai;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kReasons[4] = {"stop", "length", "", "content_filter"};
  const std::string finish = kReasons[data[0] & 3];
  const std::string reply(reinterpret_cast<const char*>(data + 1), size - 1);

  const Extracted program = extract_program(reply, finish);
  lwm::fuzz::require(program.ok != !program.error.empty(), "a program or a reason, not both");
  if (program.ok) {
    lwm::fuzz::require(program.source.find("generate_trajectory") != std::string::npos,
                       "a program names generate_trajectory");
    lwm::fuzz::require(program.source.size() <= reply.size(), "a program is part of the reply");
  }

  const Extracted direct = extract_direct(reply, finish);
  lwm::fuzz::require(direct.ok != !direct.error.empty(), "a list or a reason, not both");
  if (direct.ok) {
    const std::string list = direct_list_of(direct.source);
    lwm::fuzz::require(!list.empty(), "a wrapped list can be read back");
  } else {
    lwm::fuzz::require(direct.error.size() < 1000, "a short error");
  }
  (void)direct_list_of(reply);
  return 0;
}
