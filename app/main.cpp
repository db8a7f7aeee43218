// buoyscope: command-line entry point. Dispatches to the registered commands; every user
// error (InputError) is printed as one clear message with exit code 2, never a crash.
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "core/error.hpp"

using namespace bs::app;

static void usage() {
  std::cout << "buoyscope - explorer for a wave-energy buoy with an internal pendulum\n\n"
               "usage: buoyscope COMMAND [options]   (buoyscope COMMAND --help for details)\n\n"
               "commands:\n";
  for (const auto& c : commands()) {
    std::printf("  %-14s %s\n", c.name.c_str(), c.summary.c_str());
  }
}

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage();
    return args.empty() ? 2 : 0;
  }
  for (const auto& c : commands()) {
    if (c.name != args[0]) continue;
    std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const auto& a : rest)
      if (a == "--help" || a == "-h") {
        std::cout << c.help;
        return 0;
      }
    try {
      return c.run(rest);
    } catch (const bs::InputError& e) {
      std::cerr << "buoyscope " << c.name << ": error: " << e.what() << "\n";
      return 2;
    } catch (const bs::ModelError& e) {
      std::cerr << "buoyscope " << c.name << ": model error: " << e.what() << "\n";
      return 3;
    } catch (const std::exception& e) {
      std::cerr << "buoyscope " << c.name << ": internal error: " << e.what() << "\n";
      return 3;
    }
  }
  std::cerr << "buoyscope: unknown command '" << args[0] << "' (see buoyscope --help)\n";
  return 2;
}
