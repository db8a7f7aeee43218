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

// The exit codes of the command-line program, every command: kExitCodes below is the one
// table (`buoyscope --help` prints it; README.md "Exit codes" repeats it, checked by
// tests/cli/exit_codes_test.cpp). A sweep exits with its first failed case's code (2, 3 or 4),
// else 5 with pending cases; a script's sys.exit(N) exits N, its buoyscope.InputError 2 and
// ModelError 3.
inline constexpr int kExitOk = 0, kExitFailure = 1, kExitInput = 2, kExitModel = 3,
                     kExitInternal = 4, kExitPending = 5, kExitInterrupted = 130;

struct ExitCode {
  int code;
  const char* meaning;
};
inline constexpr ExitCode kExitCodes[] = {
    {kExitOk, "done"},
    {kExitFailure,
     "finished, but not a success, with nothing wrong in the input or the model: a `golden "
     "check` with images that differ, a script's uncaught Python exception (Python's own code)"},
    {kExitInput,
     "bad input or environment (InputError): scenario, mesh, script, option, a missing or "
     "corrupt file, an unwritable or full folder, a program that cannot be started (`plot`'s "
     "python3), no display, no OpenGL 3.3 context (OSMesa or GLFW)"},
    {kExitModel,
     "the model cannot go on (ModelError): a run that diverges, a method outside its range; the "
     "message names the time, the quantity and the parameter to change"},
    {kExitInternal, "internal error (a bug), or a sweep worker that crashed"},
    {kExitPending,
     "a sweep that ended with cases still to run (`--gather` before the tasks ran): run the "
     "same command again, or gather once the tasks are done"},
    {kExitInterrupted, "interrupted (SIGINT, SIGTERM) with the work done kept"},
};

}  // namespace bs
