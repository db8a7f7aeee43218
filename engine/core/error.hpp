// The one exception type for user-facing errors (bad scenario, mesh, script or CLI input).
// The message is complete and printed as-is by the app; the exit code is non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace bs {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& msg) : std::runtime_error(msg) {}
};

}  // namespace bs
