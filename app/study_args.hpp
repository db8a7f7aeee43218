// Arguments shared by the BIM study commands (`radiation`, `diffraction`): radius, ka list,
// output file, period counts and the discretization from SCENARIO / --set.
#pragma once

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
};

// The options every study command declares: --radius, --ka, --out, --periods, --fit-periods,
// --steps-per-period, --set (the positional SCENARIO.toml is optional).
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

}  // namespace bs::app
