// The three kinds of failure, one exit code each (app/main.cpp):
//   InputError    the user's input or environment is wrong: scenario, mesh, script, CLI, files on
//                 disk, an unwritable or full folder, a program that cannot be started, no
//                 display or no OpenGL 3.3 context (OSMesa, GLFW) (exit 2). The message names
//                 the file or key and the allowed range, or what is missing.
//   ModelError    the input is valid but the model cannot go on: a diverging run, a numerical
//                 method outside its range, a free-surface breakdown (exit 3). The message names
//                 the simulated time, the quantity and the parameter to change.
//   anything else is an internal error, a bug (exit 4).
// The message is complete and printed as-is. The exit codes are the table at the end.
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

// The exit codes of the command-line program, every command (README.md "Exit codes"):
//   0    kExitOk           done
//   1    kExitFailure      finished, but did not succeed, with no error in the input or the
//                          model: a sweep with cases still pending (`--gather` before the tasks
//                          ran), golden images that differ, a script's uncaught Python exception
//                          (other than buoyscope.InputError and ModelError: Python's own code)
//   2    kExitInput        an InputError: the user's input or environment
//   3    kExitModel        a ModelError: the model cannot go on
//   4    kExitInternal     an internal error (a bug), a crashed sweep worker
//   130  kExitInterrupted  stopped by SIGINT or SIGTERM, what was done kept (core/interrupt.hpp)
// A sweep exits with its first failed case's code (2, 3 or 4), else 1 with pending cases; a
// script's sys.exit(N) exits N. A script's buoyscope.InputError exits 2, a ModelError 3.
inline constexpr int kExitOk = 0, kExitFailure = 1, kExitInput = 2, kExitModel = 3,
                     kExitInternal = 4, kExitInterrupted = 130;

}  // namespace bs
