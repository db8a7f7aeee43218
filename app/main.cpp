// buoyscope: command-line entry point. Dispatches to the registered commands and turns the three
// kinds of failure (core/error.hpp) into one message and an exit code each: 2 for the user's
// input, 3 for a model that cannot go on, 4 for an internal error (the table of every exit code
// is in core/error.hpp). Never a crash.
#include <malloc.h>

#include <cstdio>
#include <exception>
#include <iostream>

#include "bim/blas_threads.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "core/params.hpp"
#include "core/text.hpp"
#include "physics/hydro_registry.hpp"

using namespace bs::app;

namespace {

void usage() {
  std::cout << "buoyscope " BUOYSCOPE_VERSION
               " - explorer for a wave-energy buoy with an internal pendulum\n\n"
               "usage: buoyscope COMMAND [options]   (buoyscope help COMMAND for details)\n\n"
               "commands:\n";
  for (const auto& c : commands()) std::printf("  %-14s %s\n", c.name.c_str(), c.summary.c_str());
  std::cout << "\nhydro models (hydro.model):\n";
  for (const auto& m : bs::hydro_models())
    std::printf("  %-14s %s\n", m.name.c_str(), m.summary.c_str());
  std::cout << "\nexit codes:\n";
  for (const auto& e : bs::kExitCodes)
    std::printf("  %-4d %s\n", e.code, bs::app::wrap(e.meaning, 100, 7).c_str());
  std::cout << "\nbuoyscope --version prints the version.\n";
}

// The closest command name, for "did you mean".
std::string closest_command(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& c : commands()) names.push_back(c.name);
  return bs::closest_name(name, names, 2);
}

bool wants_help(const Command& c, const std::vector<std::string>& args) {
  for (const auto& a : args) {
    if (a == "--help" || a == "-h") return true;
    if (c.pass_through && !a.empty() && a[0] != '-') return false;  // the rest is the script's
  }
  return false;
}

int run(const Command& c, std::vector<std::string> args) {
  try {
    Args a(c, std::move(args));
    return c.run(a);
  } catch (const bs::InputError& e) {
    std::cerr << "buoyscope " << c.name << ": error: " << e.what() << "\n";
    return bs::kExitInput;
  } catch (const bs::ModelError& e) {
    std::cerr << "buoyscope " << c.name << ": model error: " << e.what() << "\n";
    return bs::kExitModel;
  } catch (const std::exception& e) {
    std::cerr << "buoyscope " << c.name << ": internal error: " << e.what() << "\n";
    return bs::kExitInternal;
  } catch (...) {
    std::cerr << "buoyscope " << c.name << ": internal error: unknown exception\n";
    return bs::kExitInternal;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Keep large scratch blocks on the heap: the Froude-Krylov added-mass update rebuilds its dense
  // source problem (~150 x 150 doubles) every few steps, and with glibc's defaults each such block
  // was mmapped and unmapped, or trimmed off the heap top after its free, on every rebuild: ~90000
  // page faults and 40 % of the CPU time of a 60 s Case III run (docs/validation.md "Sweep
  // speed"). Results are unchanged (same bytes); freed memory up to the trim threshold stays with
  // the process.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  // OpenBLAS's workers sleep between calls instead of spinning (bim/blas_threads.hpp): done here,
  // before any thread of ours exists, so that setting the environment races with no reader.
  bs::bim::quiet_blas_threads();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" ||
      (args[0] == "help" && args.size() == 1)) {
    usage();
    return args.empty() ? bs::kExitInput : bs::kExitOk;
  }
  if (args[0] == "--version") {
    std::cout << "buoyscope " BUOYSCOPE_VERSION "\n";
    return bs::kExitOk;
  }
  const bool help = args[0] == "help";
  const std::string name = help ? args[1] : args[0];
  const Command* c = find_command(name);
  if (!c) {
    std::cerr << "buoyscope: unknown command '" << name << "'";
    const std::string best = closest_command(name);
    if (!best.empty()) std::cerr << " (did you mean '" << best << "'?)";
    std::cerr << "; see buoyscope --help\n";
    return bs::kExitInput;
  }
  std::vector<std::string> rest(args.begin() + (help ? 2 : 1), args.end());
  if (help || wants_help(*c, rest)) {
    std::cout << c->help();
    return bs::kExitOk;
  }
  return run(*c, std::move(rest));
}
