#include <lwm/demand.hpp>

#include <cstdio>
#include <cstdlib>

namespace lwm::detail {

void demand_failed(const char* condition, const char* file, int line) noexcept {
  std::fprintf(stderr, "%s:%d: LWM_DEMAND(%s) failed (a broken invariant: a bug in the code, not a bad input)\n",
               file, line, condition);
  std::fflush(stderr);
  std::abort();
}

}  // namespace lwm::detail
