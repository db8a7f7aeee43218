// The InputError message that a callable throws ("" when it does not throw), for the tests of
// user-facing error messages.
#pragma once

#include <functional>
#include <string>

#include "core/error.hpp"

namespace bs::test {

inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace bs::test
