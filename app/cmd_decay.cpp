// `buoyscope decay`: free-decay run in calm water (heave, pitch or roll), natural frequency and
// damping ratio from zero crossings and the logarithmic decrement, as JSON.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json.hpp"
#include "hydro/decay.hpp"
#include "physics/hydro_registry.hpp"

namespace bs::app {
namespace {

const char* kDescription =
    "Releases the hull in calm water (waves off) from its equilibrium displaced by A and prints\n"
    "JSON: damped and undamped natural frequency (Hz), damping ratio, logarithmic decrement, the\n"
    "zero crossings and peaks used. Needs a hydro model with a restoring force (see --help's list\n"
    "of models), e.g. hydro.model = \"froude-krylov\".\n";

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
  Progress progress("decay", T, pmode);
  hydro::DecayRun r = hydro::run_decay(params, scenario, mode, a, T, hydro::kDecayRateHz,
                                       [&](double t, double) { progress.update(t); });
  progress.finish();
  const auto& d = r.result;
  if (csv) {
    std::ostringstream s;
    s.precision(10);
    s << "t," << r.mode << "\n";
    for (size_t i = 0; i < r.t.size(); ++i) s << r.t[i] << "," << r.x[i] << "\n";
    write_file_atomic(*csv, s.str());
  }
  constexpr int kDigits = 6;  // the numbers as printed
  auto num = [](double x) { return json_number(x, kDigits); };
  const Json j = {{"mode", r.mode},
                  {"hydro_model", params.text("hydro.model")},
                  {"initial_offset", num(d.initial_offset)},
                  {"equilibrium", num(d.equilibrium)},
                  {"damped_frequency_hz", num(d.damped_frequency_hz)},
                  {"natural_frequency_hz", num(d.natural_frequency_hz)},
                  {"damping_ratio", num(d.damping_ratio)},
                  {"log_decrement", num(d.log_decrement)},
                  {"zero_crossings", d.zero_crossings},
                  {"peaks", d.peaks}};
  if (d.zero_crossings < 3)
    throw InputError(scenario + ": fewer than 3 zero crossings in " +
                     std::to_string(duration ? *duration : 15.0) +
                     " s (overdamped or too short); try a longer --duration");
  std::cout << json_document(j, kDigits);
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
