#pragma once
// Invariants: LWM_DEMAND(condition) checks what only a bug in lwm's own code can break (an index
// out of range, a body id no lookup returned, sizes that must agree). When the condition is false
// it prints the file, the line and the condition to stderr and aborts, in every build: it does not
// depend on NDEBUG. What a user can cause (a bad config, scene file, program or LLM reply) is an
// lwm::Error instead (lwm/error.hpp), reported and survived.
//
//   LWM_DEMAND(q.size() == dof());

namespace lwm::detail {

/// Prints "<file>:<line>: LWM_DEMAND(<condition>) failed" to stderr and aborts.
[[noreturn]] void demand_failed(const char* condition, const char* file, int line) noexcept;

}  // namespace lwm::detail

/// Aborts with the file, the line and the condition's text unless `condition` holds.
#define LWM_DEMAND(condition) \
  ((condition) ? static_cast<void>(0) : ::lwm::detail::demand_failed(#condition, __FILE__, __LINE__))
