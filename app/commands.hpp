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
  // unit "": the lines show the fraction alone (no "N of M unit"), e.g. the overall progress of
  // several runs of unequal length as a fraction of 1.
  Progress(std::string label, double total, ProgressMode mode = ProgressMode::Auto,
           std::string unit = "s");
  ~Progress();  // a bar left drawn (an exception) gets its newline
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void update(double done);
  void finish();  // complete: the bar at 100 %
  void stop();    // interrupted or failed: where it stopped, not 100 %
  // What runs now ("ka 2 of 3"), shown in the lines from the next update on.
  void note(std::string text) { note_ = std::move(text); }
  // A line of its own on stderr that leaves the bar intact (it is redrawn at the next update).
  void message(const std::string& line);

 private:
  std::string counts() const;  // "N of M unit, " ("" without a unit) and the note
  std::string label_, unit_, note_;
  double total_;
  ProgressMode mode_;
  double start_;
  double last_ = -1, done_ = 0;
  int printed_decile_ = 0;
  int bar_width_ = 0;  // characters of the bar on the terminal's line (0: none drawn)
  bool ended_ = false;
};

// 0.4 -> "0.4 s", 312 -> "5 min 12 s", 7500 -> "2 h 05 min".
std::string wall_time_text(double seconds);
// Decimal units: 812 -> "812 B", 12300 -> "12.3 kB", 4.5e6 -> "4.5 MB", 2.1e9 -> "2.1 GB".
std::string byte_size_text(double bytes);

// "1 row", "3 rows": n and `what`, plural with an "s".
std::string count_text(std::size_t n, const std::string& what);

// A run estimated to take longer than this (s) prints its estimated wall time and outputs first.
constexpr double kLongRunS = 30;

// The wall time of a long run estimated from its first part (measured, not modelled): update()
// with the work done so far (any unit, of `total`); once `min_wall_s` has passed since the first
// call (the start of the timed part, after any setup) or `min_fraction` of the rest is done,
// update() returns true, once: total_s() is then the time from construction to now plus the
// rest at the rate measured since the first call.
class WallEstimate {
 public:
  explicit WallEstimate(double total, double min_wall_s = 1.0, double min_fraction = 0.05);
  bool update(double done);
  double total_s() const { return total_s_; }
  double measured_s() const { return measured_s_; }  // the timed part the estimate is made from
  double done_at() const { return done_at_; }        // the work done when it was made
  // "estimated 4 min 38 s wall time (from the first 1.0 s)"
  std::string text() const;

 private:
  double total_, min_wall_, min_fraction_;
  double created_, first_ = -1, first_done_ = 0;
  double total_s_ = 0, measured_s_ = 0, done_at_ = 0;
  bool made_ = false;
};

}  // namespace bs::app
