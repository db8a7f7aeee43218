// Shared argument parsing of the BIM study commands; see study_args.hpp.
#include "study_args.hpp"

#include <algorithm>
#include <iostream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace bs::app {

std::vector<double> number_list(const std::string& opt, const std::string& s, double lo, double hi,
                                bool lo_open, const std::string& what) {
  std::vector<double> out;
  std::istringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end || !(lo_open ? x > lo : x >= lo) || x > hi)
      throw InputError(opt + " " + s + ": expected " + what);
    out.push_back(x);
  }
  if (out.empty()) throw InputError(opt + ": empty list");
  return out;
}

std::vector<Option> study_options() {
  return {{"--radius", "R", "hemisphere radius in m, 0.001 to 1000 (required)"},
          {"--ka", "LIST", "comma-separated values of ka = w^2 R / g, e.g. 0.5,1,2 (required)"},
          {"--out", "F.csv", "output CSV (required)"},
          {"--periods", "N", "simulated periods (default 8)"},
          {"--fit-periods", "N", "periods of the Fourier fit at the end of the run (default 3)"},
          {"--steps-per-period", "N",
           "time steps per period (default 100, raised to the free-surface grid's stability "
           "limit when needed; an explicit value is used as given or refused)"},
          set_option(),
          {"--progress", "MODE",
           "auto (default: a bar on a terminal, else a line every 10 %), bar, plain or none: "
           "the progress over all the --ka values (each weighing the same), naming the one "
           "running; a study estimated over 30 s prints its estimated wall time first"}};
}

Command with_study_options(Command c) {
  for (auto& o : study_options()) c.options.push_back(std::move(o));
  return c;
}

StudyArgs parse_study_args(const std::string& command, Args& args) {
  auto sets = args.values("--set");
  auto radius = args.number("--radius", 1e-3, 1e3);
  auto ka_s = args.value("--ka");
  auto out = args.value("--out");
  const int periods = static_cast<int>(args.integer("--periods", 3, 1000).value_or(8));
  const int fit = static_cast<int>(args.integer("--fit-periods", 1, 1000).value_or(3));
  const auto spp_opt = args.integer("--steps-per-period", 10, 100000);
  const int spp = static_cast<int>(spp_opt.value_or(100));
  const ProgressMode progress = progress_mode(args);
  auto scenario = args.optional_positional();
  args.finish();
  if (!radius) throw InputError(command + ": --radius R is required (m, 0.001 to 1000)");
  if (!ka_s) throw InputError(command + ": --ka LIST is required (e.g. 0.5,1,2)");
  if (!out) throw InputError(command + ": --out F.csv is required");
  if (fit + 2 > periods) throw InputError(command + ": --fit-periods must be <= --periods - 2");
  StudyArgs s;
  s.radius = *radius;
  s.kas = number_list("--ka", *ka_s, 0, 100, true, "a comma-separated list of numbers in (0, 100]");
  s.out = *out;
  Scenario p = scenario ? load_scenario(*scenario, sets) : Scenario();
  if (!scenario)
    for (const auto& a : sets) p.apply_override(a);
  s.config.radius = s.radius;
  s.config.freeboard = 0.4 * s.radius;
  bim::apply_params(p, s.config);
  s.config.periods = periods;
  s.config.fit_periods = fit;
  s.config.steps_per_period = spp;
  s.config.auto_steps = !spp_opt;  // an explicit value is used as given (or refused)
  s.progress = progress;
  return s;
}

void stop_if_interrupted() {
  if (interrupt_requested()) throw StudyInterrupted{};
}

void report_interrupted(const std::string& label, const std::string& where, const std::string& done,
                        const std::string& wrote) {
  std::cerr << label << ": interrupted " << where << " (" << done << " finished; "
            << (wrote.empty() ? "nothing written" : wrote) << ")\n";
}

std::string of_text(std::size_t done, std::size_t total, const std::string& what) {
  return std::to_string(done) + " of " + std::to_string(total) + " " + what;
}

bim::StudyProgress RunsProgress::run(std::size_t i, const std::string& what) {
  std::string note = what;
  if (runs_ > 1) note += ", run " + std::to_string(i + 1) + " of " + std::to_string(runs_);
  progress_.note(note);
  const double n = static_cast<double>(std::max<std::size_t>(runs_, 1));
  return [this, i, n](double done, double total) {
    stop_if_interrupted();
    const double f = total > 0 ? std::clamp(done / total, 0.0, 1.0) : 1.0;
    const double overall = (static_cast<double>(i) + f) / n;
    if (estimate_.update(overall) && estimate_.total_s() > kLongRunS)
      progress_.message(label_ + ": " + estimate_.text() +
                        (outputs_.empty() ? "" : "; " + outputs_));
    progress_.update(overall);
  };
}

int run_study_values(const std::string& label, const StudyArgs& st, const std::string& header,
                     const std::string& outputs, const StudyValue& one) {
  InterruptGuard signals;
  RunsProgress progress(label, st.kas.size(), st.progress, outputs);
  std::string rows;
  bim::StudyConfig c = st.config;
  for (size_t i = 0; i < st.kas.size(); ++i) {
    const double ka = st.kas[i];
    c.progress = progress.run(i, "ka " + short_number(ka));
    std::string mine;
    try {
      const std::string line = one(ka, c, mine);
      rows += mine;
      progress.message(line);
    } catch (const StudyInterrupted&) {
      progress.stop();
      if (i > 0) write_file_atomic(st.out, header + rows);
      report_interrupted(label, "during ka " + short_number(ka),
                         of_text(i, st.kas.size(), "values"),
                         i > 0 ? "wrote " + st.out + " with their rows" : "");
      return kExitInterrupted;
    }
  }
  progress.finish();
  write_file_atomic(st.out, header + rows);
  std::cerr << "wrote " << st.out << "\n";
  return 0;
}

}  // namespace bs::app
