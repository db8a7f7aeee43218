// The command table of the buoyscope CLI (docs/architecture.md "Adding a command"). A command is
// declared once: its name, summary, positional arguments, description and options. The parser
// (Args) reads only declared options and `--help` is generated from the same declaration, so the
// help and the behaviour cannot drift apart. Each cmd_*.cpp registers one command.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace bs::app {

struct Option {
  std::string name;     // "--out"
  std::string value;    // what follows it, e.g. "DIR" ("" for a flag)
  std::string help;     // what it does and its default; may be several sentences
  bool repeat = false;  // may be given more than once (e.g. --set)
};

class Args;

struct Command {
  std::string name;
  std::string summary;      // one line for `buoyscope --help`
  std::string arguments;    // the positional part of the usage line, e.g. "SCENARIO.toml"
  std::string description;  // paragraphs after the usage line (what it does, what it writes)
  std::vector<Option> options;
  std::function<int(Args&)> run;
  // Arguments after the first positional one go to the command untouched (`script FILE.py
  // ARGS...`): only a leading --help asks for help.
  bool pass_through = false;

  std::string help() const;  // the full `buoyscope NAME --help` text
  const Option* option(const std::string& name) const;
};

std::vector<Command>& commands();
const Command* find_command(const std::string& name);
struct Register {
  explicit Register(Command c) { commands().push_back(std::move(c)); }
};

// Options several commands share.
Option set_option();  // --set section.key=value (repeatable)

// The command line of one command, read against its declared options. Asking for an option that
// the command does not declare is a bug (std::logic_error); an undeclared option on the command
// line is the user's mistake (InputError from finish()).
class Args {
 public:
  Args(const Command& command, std::vector<std::string> argv);
  bool flag(const std::string& name);                         // --name
  std::optional<std::string> value(const std::string& name);  // --name V or --name=V
  std::vector<std::string> values(const std::string& name);   // repeatable
  std::optional<double> number(const std::string& name, double min, double max);
  std::optional<long> integer(const std::string& name, long min, long max);
  std::string positional(const std::string& what);  // required
  std::optional<std::string> optional_positional();
  std::vector<std::string> rest();  // everything not used yet, in order (pass-through commands)
  void finish();                    // throws on anything left over
  const Command& command() const { return *command_; }

 private:
  const Option& declared(const std::string& name, bool takes_value) const;
  const Command* command_;
  std::vector<std::string> argv_;
  std::vector<bool> used_;
};

// Word-wrap `text` to `width` columns, every line after the first indented by `indent`.
std::string wrap(const std::string& text, size_t width, size_t indent);

// A number as a user would write it: 1e+06 -> "1000000", 0.5 -> "0.5".
std::string short_number(double x);

// Load SCENARIO with --set overrides applied (throws InputError).
Scenario load_scenario(const std::string& path, const std::vector<std::string>& sets);

// Progress on stderr: "bar" redraws a bar with the ETA in place (a terminal), "plain" prints a
// line at every 10 % (logs, pipes, batch jobs), "none" is silent; "auto" is "bar" on a terminal
// and "plain" otherwise.
enum class ProgressMode { Auto, Bar, Plain, None };
Option progress_option();                // --progress auto|bar|plain|none
ProgressMode progress_mode(Args& args);  // reads --progress (InputError for another word)

class Progress {
 public:
  Progress(std::string label, double total, ProgressMode mode = ProgressMode::Auto,
           std::string unit = "s");
  void update(double done);
  void finish();  // complete: the bar at 100 %
  void stop();    // interrupted or failed: where it stopped, not 100 %

 private:
  std::string label_, unit_;
  double total_;
  ProgressMode mode_;
  double start_;
  double last_ = -1, done_ = 0;
  int printed_decile_ = 0;
};

}  // namespace bs::app
