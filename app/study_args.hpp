// Arguments shared by the BIM study commands (`radiation`, `diffraction`, `beach`): radius, ka
// list, output file, period counts and the discretization from SCENARIO / --set; and how the
// study commands (those and `hump`, `decay`, `ch2-map`) stop on an interrupt.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bim/studies.hpp"
#include "commands.hpp"

namespace bs::app {

struct StudyArgs {
  double radius = 0;
  std::vector<double> kas;
  std::string out;
  bim::StudyConfig config;  // hemisphere of `radius`, topside 0.4 R, [hull]/[hydro.bim] applied
  ProgressMode progress = ProgressMode::Auto;
};

// The options every study command declares: --radius, --ka, --out, --periods, --fit-periods,
// --steps-per-period, --set, --progress (the positional SCENARIO.toml is optional).
std::vector<Option> study_options();

// The command with study_options() after its own options (for its Register).
Command with_study_options(Command c);

// A comma-separated list of numbers in [lo, hi] ((lo, hi] when lo_open); InputError naming the
// option, its text and `what` was expected otherwise.
std::vector<double> number_list(const std::string& opt, const std::string& s, double lo, double hi,
                                bool lo_open, const std::string& what);

// Reads those options and the optional SCENARIO from `args` (the command's own options must be
// read before) and checks them.
StudyArgs parse_study_args(const std::string& command, Args& args);

// Thrown by the progress callbacks of the study commands (a RunsProgress's among them) when an
// interrupt was requested (stop_if_interrupted() in them). The engine's study runs keep what they
// finished when their progress callback throws (bim/studies.hpp, hydro/decay.hpp,
// physics/ch2_study.hpp).
struct StudyInterrupted {};
void stop_if_interrupted();

// The line on stderr of a study stopped by an interrupt: "LABEL: interrupted WHERE (DONE
// finished; WROTE)", "nothing written" for an empty WROTE, e.g. "radiation: interrupted during
// ka 1.5 (1 of 3 values finished; wrote F.csv with their rows)". The command exits
// kExitInterrupted (130).
void report_interrupted(const std::string& label, const std::string& where, const std::string& done,
                        const std::string& wrote);
// "1 of 3 values"
std::string of_text(std::size_t done, std::size_t total, const std::string& what);

// The overall progress of a study's runs on one Progress (a fraction of 1, each run weighing the
// same): the steps of run i move it from i / n to (i + 1) / n, and the lines name the run
// ("ka 1, run 2 of 3").
// A study estimated at more than 30 s says so first, with its outputs (`outputs`, e.g. "writes
// F.csv, 3 rows"), from the time of its first steps.
class RunsProgress {
 public:
  RunsProgress(const std::string& label, std::size_t runs, ProgressMode mode,
               std::string outputs = "")
      : label_(label), outputs_(std::move(outputs)), progress_(label, 1.0, mode, ""), runs_(runs) {}
  // The callback of run i (0-based), `what` its name ("ka 1").
  bim::StudyProgress run(std::size_t i, const std::string& what);
  // A result line: on its own line, the bar kept.
  void message(const std::string& line) { progress_.message(line); }
  void finish() { progress_.finish(); }
  void stop() { progress_.stop(); }  // interrupted: where it stopped

 private:
  std::string label_, outputs_;
  Progress progress_;
  std::size_t runs_;
  WallEstimate estimate_{1.0};
};

// One --ka value of a study: runs it with config c (its progress callback set), appends its CSV
// rows to `rows` and returns the result line printed after it.
using StudyValue =
    std::function<std::string(double ka, const bim::StudyConfig& c, std::string& rows)>;

// The study commands' loop: every --ka value in turn on one RunsProgress (`outputs` as there),
// then st.out (header + rows) written atomically. A SIGINT / SIGTERM stops the running value at
// its next progress call: the finished values' rows are written (the running one's are
// discarded), a line says how far it got, and the return is kExitInterrupted (130).
int run_study_values(const std::string& label, const StudyArgs& st, const std::string& header,
                     const std::string& outputs, const StudyValue& one);

}  // namespace bs::app
