// The three kinds of failure, one exit code each (app/main.cpp):
//   InputError    the user's input or environment is wrong: scenario, mesh, script, CLI, files on
//                 disk, an unwritable folder (exit 2). The message names the file or key and the
//                 allowed range.
//   ModelError    the input is valid but the model cannot go on: a diverging run, a numerical
//                 method outside its range, a free-surface breakdown (exit 3). The message names
//                 the simulated time, the quantity and the parameter to change.
//   anything else is an internal error, a bug (exit 4).
// The message is complete and printed as-is.
#pragma once

#include <cstdio>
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
  // "at t = 12.3 s: <what>; <advice>": what went wrong (quantity and value) and what to change.
  ModelError(double t, const std::string& what, const std::string& advice)
      : std::runtime_error(format(t, what, advice)) {}

 private:
  static std::string format(double t, const std::string& what, const std::string& advice) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "at t = %.6g s: ", t);
    return buf + what + (advice.empty() ? "" : "; " + advice);
  }
};

// Exit codes of the command-line program, by kind.
inline constexpr int kExitInput = 2, kExitModel = 3, kExitInternal = 4;

}  // namespace bs
