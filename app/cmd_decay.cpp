// `buoyscope decay`: free-decay run in calm water (heave, pitch or roll), natural frequency and
// damping ratio from zero crossings and the logarithmic decrement, as JSON.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "core/error.hpp"
#include "hydro/decay.hpp"

namespace bs::app {
namespace {

const char* kHelp =
    "usage: buoyscope decay SCENARIO.toml --mode heave|pitch|roll [--amplitude A]\n"
    "                       [--duration T] [--set section.key=value]... [--csv FILE]\n\n"
    "Releases the hull in calm water (waves off) from its equilibrium displaced by A\n"
    "(heave: metres, default 0.03; pitch/roll: radians, default 0.1) and prints JSON:\n"
    "damped and undamped natural frequency (Hz), damping ratio, logarithmic decrement, the\n"
    "zero crossings and peaks used. Use hydro.model = \"froude-krylov\" (or any hull model).\n\n"
    "options:\n"
    "  --mode M       heave, pitch or roll (required)\n"
    "  --amplitude A  initial offset (m or rad)\n"
    "  --duration T   simulated time, s (default 15)\n"
    "  --csv FILE     also write t,x of the analysed signal\n"
    "  --set k=v      override a parameter; repeatable\n";

int run(const std::vector<std::string>& argv) {
  Args args("decay", argv);
  auto sets = args.values("--set");
  auto mode_s = args.value("--mode");
  auto amp = args.number("--amplitude", -10.0, 10.0);
  auto duration = args.number("--duration", 0.1, 1e5);
  auto csv = args.value("--csv");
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
  ParamSet params = load_scenario(scenario, sets);
  if (params.text("hydro.model") == "none" || params.text("hydro.model") == "prescribed")
    throw InputError(scenario + ": hydro.model = \"" + params.text("hydro.model") +
                     "\" has no restoring force; use --set hydro.model='\"froude-krylov\"'");
  hydro::DecayRun r = hydro::run_decay(params, scenario, mode, a, duration ? *duration : 15.0);
  const auto& d = r.result;
  if (csv) {
    std::ostringstream s;
    s.precision(10);
    s << "t," << r.mode << "\n";
    for (size_t i = 0; i < r.t.size(); ++i) s << r.t[i] << "," << r.x[i] << "\n";
    write_text_atomic(*csv, s.str());
  }
  std::ostringstream o;
  o.precision(6);
  o << "{\n  \"mode\": \"" << r.mode << "\",\n  \"hydro_model\": \"" << params.text("hydro.model")
    << "\",\n  \"initial_offset\": " << d.initial_offset
    << ",\n  \"equilibrium\": " << d.equilibrium
    << ",\n  \"damped_frequency_hz\": " << d.damped_frequency_hz
    << ",\n  \"natural_frequency_hz\": " << d.natural_frequency_hz
    << ",\n  \"damping_ratio\": " << d.damping_ratio
    << ",\n  \"log_decrement\": " << d.log_decrement
    << ",\n  \"zero_crossings\": " << d.zero_crossings << ",\n  \"peaks\": " << d.peaks << "\n}\n";
  if (d.zero_crossings < 3)
    throw InputError(scenario + ": fewer than 3 zero crossings in " +
                     std::to_string(duration ? *duration : 15.0) +
                     " s (overdamped or too short); try a longer --duration");
  std::cout << o.str();
  return 0;
}

Register reg({"decay", "free decay in calm water: natural frequency and damping (JSON)", kHelp,
              run});

}  // namespace
}  // namespace bs::app
