#pragma once
// What a call throws, as text, for tests of error messages.
#include <exception>
#include <functional>
#include <string>

namespace lwm_test {

/// The what() of the exception `f` throws, or "(no error)" when it returns normally.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace lwm_test
