// User-facing exceptions: InputError for bad scenario, mesh, script or CLI input (exit 2), and
// ModelError for a model that cannot go on with valid input (a numerical method outside its
// range; exit 3). The message is complete and printed as-is by the app.
#pragma once

#include <stdexcept>
#include <string>

namespace bs {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& msg) : std::runtime_error(msg) {}
};

class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& msg) : std::runtime_error(msg) {}
};

}  // namespace bs
