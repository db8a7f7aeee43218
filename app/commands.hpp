// Command registry of the buoyscope CLI and the argument helpers every command shares.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "physics/model.hpp"

namespace bs::app {

struct Command {
  std::string name;
  std::string summary;  // one line for `buoyscope --help`
  std::string help;     // full text for `buoyscope NAME --help`
  std::function<int(const std::vector<std::string>&)> run;
};

std::vector<Command>& commands();
struct Register {
  explicit Register(Command c) { commands().push_back(std::move(c)); }
};

// Simple argument cursor: flags with values, repeated --set, positionals.
class Args {
 public:
  Args(const std::string& command, const std::vector<std::string>& argv);
  bool flag(const std::string& name);                         // --name
  std::optional<std::string> value(const std::string& name);  // --name V or --name=V
  std::vector<std::string> values(const std::string& name);   // repeated
  std::optional<double> number(const std::string& name, double min, double max);
  std::optional<long> integer(const std::string& name, long min, long max);
  std::string positional(const std::string& what);  // required
  std::optional<std::string> optional_positional();
  void finish();  // throws on anything left over
  bool wants_help() const { return help_; }

 private:
  std::string command_;
  std::vector<std::string> argv_;
  std::vector<bool> used_;
  bool help_ = false;
};

// Load SCENARIO with --set overrides applied (throws InputError).
ParamSet load_scenario(const std::string& path, const std::vector<std::string>& sets);

// Make a folder (and parents); throws InputError naming it.
void make_dir(const std::string& dir);
// Write a text file atomically (tmp + rename) so nothing half-written replaces a good file.
void write_text_atomic(const std::string& path, const std::string& text);

// Progress bar with ETA on a terminal (stderr), silent otherwise.
class Progress {
 public:
  Progress(std::string label, double total);
  void update(double done);
  void finish();

 private:
  std::string label_;
  double total_;
  bool tty_;
  double start_;
  double last_ = -1;
};

}  // namespace bs::app
