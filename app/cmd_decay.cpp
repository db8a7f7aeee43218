// `buoyscope decay`: free-decay run in calm water (heave, pitch or roll), natural frequency and
// damping ratio from zero crossings and the logarithmic decrement, as JSON.
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/json.hpp"
#include "hydro/decay.hpp"
#include "physics/hydro_registry.hpp"
#include "study_args.hpp"

namespace bs::app {
namespace {

const char* kDescription =
    "Releases the hull in calm water (waves off) from its equilibrium displaced by A and prints\n"
    "JSON: damped and undamped natural frequency (Hz), damping ratio, logarithmic decrement, the\n"
    "zero crossings and peaks used. Needs a hydro model with a restoring force (see --help's list\n"
    "of models), e.g. hydro.model = \"froude-krylov\".\n"
    "Ctrl-C (or SIGTERM) stops the run within 1 % of the duration: the samples up to then are\n"
    "analysed and written as a run of that duration would (the JSON when they hold 3 zero\n"
    "crossings, --csv in any case), a line says how far it got, exit status 130.\n";

// t,MODE: the analysed signal.
std::string decay_csv(const hydro::DecayRun& r) {
  std::ostringstream s;
  s.precision(10);
  s << "t," << r.mode << "\n";
  for (size_t i = 0; i < r.t.size(); ++i) s << r.t[i] << "," << r.x[i] << "\n";
  return s.str();
}

// What the command prints: the analysis of r as JSON.
std::string decay_json(const hydro::DecayRun& r, const std::string& model) {
  const auto& d = r.result;
  constexpr int kDigits = 6;  // the numbers as printed
  auto num = [](double x) { return json_number(x, kDigits); };
  const Json j = {{"mode", r.mode},
                  {"hydro_model", model},
                  {"initial_offset", num(d.initial_offset)},
                  {"equilibrium", num(d.equilibrium)},
                  {"damped_frequency_hz", num(d.damped_frequency_hz)},
                  {"natural_frequency_hz", num(d.natural_frequency_hz)},
                  {"damping_ratio", num(d.damping_ratio)},
                  {"log_decrement", num(d.log_decrement)},
                  {"zero_crossings", d.zero_crossings},
                  {"peaks", d.peaks}};
  return json_document(j, kDigits);
}

// An interrupted run: the samples up to the stop analysed and written as a run of that duration
// would (nothing when no step was done), the line that says how far it got.
int stop_early(hydro::DecayRun& r, double duration, const std::optional<std::string>& csv,
               const std::string& model, const std::string& scenario) {
  const double reached = r.t.empty() ? 0 : r.t.back();
  char where[64], done[96];
  std::snprintf(where, sizeof where, "at t %.6g s", reached);
  std::snprintf(done, sizeof done, "%.6g of %.6g s", reached, duration);
  if (r.t.size() < 2) {
    report_interrupted("decay", where, done, "");
    return kExitInterrupted;
  }
  hydro::analyze_decay_run(r, scenario);
  std::string wrote;
  if (csv) {
    write_file_atomic(*csv, decay_csv(r));
    wrote = "wrote " + *csv + " with the samples up to then; ";
  }
  const int n = r.result.zero_crossings;
  if (n >= 3) {
    std::cout << decay_json(r, model);
    wrote += "printed the analysis of " + std::string(csv ? "them" : "the samples up to then");
  } else {
    wrote += std::to_string(n) + " zero crossings are too few to analyse, no JSON";
  }
  report_interrupted("decay", where, done, wrote);
  return kExitInterrupted;
}

int run(Args& args) {
  auto sets = args.values("--set");
  auto mode_s = args.value("--mode");
  auto amp = args.number("--amplitude", -10.0, 10.0);
  auto duration = args.number("--duration", 0.1, 1e5);
  auto csv = args.value("--csv");
  const ProgressMode pmode = progress_mode(args);
  std::string scenario = args.positional("SCENARIO");
  args.finish();
  if (!mode_s) throw InputError("--mode is required: heave, pitch or roll");
  hydro::DecayMode mode;
  if (*mode_s == "heave")
    mode = hydro::DecayMode::Heave;
  else if (*mode_s == "pitch")
    mode = hydro::DecayMode::Pitch;
  else if (*mode_s == "roll")
    mode = hydro::DecayMode::Roll;
  else
    throw InputError("--mode " + *mode_s + ": allowed: heave, pitch, roll");
  const double a = amp ? *amp : (mode == hydro::DecayMode::Heave ? 0.03 : 0.1);
  if (a == 0) throw InputError("--amplitude must not be 0");
  Scenario params = load_scenario(scenario, sets);
  const HydroModelInfo* info = find_hydro_model(params.text("hydro.model"));
  if (info && !info->restoring) {
    std::string with;
    for (const auto& m : hydro_models())
      if (m.restoring) with += (with.empty() ? "" : ", ") + m.name;
    throw InputError(scenario + ": hydro.model = \"" + info->name +
                     "\" has no restoring force; use one of " + with +
                     ", e.g. --set hydro.model='\"froude-krylov\"'");
  }
  const double T = duration ? *duration : 15.0;
  const std::string model = params.text("hydro.model");
  InterruptGuard signals;  // Ctrl-C: stop at the next progress call, keep the samples up to it
  Progress progress("decay", T, pmode);
  hydro::DecayRun r;
  try {
    hydro::run_decay(r, params, scenario, mode, a, T, hydro::kDecayRateHz, [&](double t, double) {
      progress.update(t);
      stop_if_interrupted();  // after the sample at t (kept)
    });
  } catch (const StudyInterrupted&) {
    progress.stop();
    return stop_early(r, T, csv, model, scenario);
  }
  progress.finish();
  if (csv) write_file_atomic(*csv, decay_csv(r));
  if (r.result.zero_crossings < 3)
    throw InputError(scenario + ": fewer than 3 zero crossings in " +
                     std::to_string(duration ? *duration : 15.0) +
                     " s (overdamped or too short); try a longer --duration");
  std::cout << decay_json(r, model);
  return 0;
}

Register reg({"decay",
              "free decay in calm water: natural frequency and damping (JSON)",
              "SCENARIO.toml",
              kDescription,
              {{"--mode", "heave|pitch|roll", "degree of freedom released (required)"},
               {"--amplitude", "A",
                "initial offset: metres in heave (default 0.03), radians in pitch and roll "
                "(default 0.1)"},
               {"--duration", "T", "simulated time in seconds (default 15)"},
               {"--csv", "FILE", "also write t,x of the analysed signal"},
               set_option(),
               progress_option()},
              run});

}  // namespace
}  // namespace bs::app
