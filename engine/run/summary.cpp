// summary.json read back; see summary.hpp.
#include "run/summary.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <utility>

#include "core/error.hpp"

namespace bs::run {

namespace {

class Reader {
 public:
  Reader(const std::string& text, const std::string& source) : s_(text), source_(source) {}

  std::vector<JsonScalar> document() {
    std::vector<JsonScalar> out;
    skip();
    object("", out);
    skip();
    if (i_ != s_.size()) fail("text after the object");
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_ + ": not a valid summary (" + what + " at offset " +
                     std::to_string(i_) + ")");
  }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t'))
      ++i_;
  }
  void expect(char c) {
    skip();
    if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }
  static void utf8(unsigned cp, std::string& out) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  std::string string() {
    expect('"');
    std::string out;
    while (true) {
      if (i_ >= s_.size()) fail("unterminated string");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) fail("unterminated string");
      const char e = s_[i_++];
      switch (e) {
        case 'n':
          out += '\n';
          break;
        case 't':
          out += '\t';
          break;
        case 'r':
          out += '\r';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'u': {
          if (i_ + 4 > s_.size()) fail("bad \\u escape");
          char* end = nullptr;
          const std::string hex = s_.substr(i_, 4);
          const unsigned long cp = std::strtoul(hex.c_str(), &end, 16);
          if (*end) fail("bad \\u escape");
          utf8(static_cast<unsigned>(cp), out);
          i_ += 4;
          break;
        }
        default:
          fail("bad escape");
      }
    }
  }
  void value(const std::string& key, std::vector<JsonScalar>& out) {
    skip();
    if (i_ >= s_.size()) fail("missing value");
    JsonScalar v;
    v.key = key;
    const char c = s_[i_];
    if (c == '{') {
      object(key, out);
      return;
    }
    if (c == '[') {  // an array of scalars: key[0], key[1], ...
      array(key, out);
      return;
    }
    if (c == '"') {
      v.kind = JsonScalar::String;
      v.text = string();
    } else if (literal("true")) {
      v.kind = JsonScalar::Bool;
      v.text = "true";
      v.number = 1;
    } else if (literal("false")) {
      v.kind = JsonScalar::Bool;
      v.text = "false";
    } else if (literal("null")) {
      v.kind = JsonScalar::Null;
      v.number = std::numeric_limits<double>::quiet_NaN();
    } else {
      const char* begin = s_.c_str() + i_;
      char* end = nullptr;
      v.number = std::strtod(begin, &end);
      if (end == begin || !std::isfinite(v.number)) fail("bad number");
      v.kind = JsonScalar::Number;
      v.text.assign(begin, static_cast<size_t>(end - begin));
      i_ += static_cast<size_t>(end - begin);
    }
    out.push_back(std::move(v));
  }
  void array(const std::string& key, std::vector<JsonScalar>& out) {
    expect('[');
    skip();
    if (i_ < s_.size() && s_[i_] == ']') {
      ++i_;
      return;
    }
    for (int n = 0;; ++n) {
      skip();
      if (i_ < s_.size() && (s_[i_] == '[' || s_[i_] == '{')) fail("nested arrays are not read");
      value(key + "[" + std::to_string(n) + "]", out);
      skip();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      expect(']');
      return;
    }
  }
  void object(const std::string& prefix, std::vector<JsonScalar>& out) {
    expect('{');
    skip();
    if (i_ < s_.size() && s_[i_] == '}') {
      ++i_;
      return;
    }
    while (true) {
      skip();
      const std::string k = string();
      expect(':');
      value(prefix.empty() ? k : prefix + "." + k, out);
      skip();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      expect('}');
      return;
    }
  }

  const std::string& s_;
  const std::string& source_;
  size_t i_ = 0;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// "initial_position_m" for "initial_position_m[2]": an array element is described by its array.
std::string array_key(const std::string& key) {
  if (key.empty() || key.back() != ']') return key;
  const auto open = key.rfind('[');
  return open == std::string::npos ? key : key.substr(0, open);
}

}  // namespace

std::vector<JsonScalar> json_scalars(const std::string& text, const std::string& source) {
  return Reader(text, source).document();
}

std::string summary_unit(const std::string& raw) {
  const std::string key = array_key(raw);
  // Keys whose suffix is not a unit: the cos-2s exponent s is dimensionless.
  if (key == "sea_state.spreading_s") return "";
  // Longest suffix first.
  // clang-format off
  static const std::pair<const char*, const char*> kSuffix[] = {
      {"_rad_per_rad", "rad/rad"}, {"_m_per_m", "m/m"}, {"_w_m", "W/m"}, {"_m_s", "m/s"},
      {"_n_m", "N m"}, {"_hz", "Hz"}, {"_kg", "kg"}, {"_deg", "deg"}, {"_rad", "rad"},
      {"_w", "W"}, {"_j", "J"}, {"_m", "m"}, {"_n", "N"}, {"_s", "s"}};
  // clang-format on
  for (const auto& [tail, unit] : kSuffix)
    if (ends_with(key, tail)) return unit;
  return "";
}

std::string summary_description(const std::string& raw) {
  const std::string key = array_key(raw);
  static const std::pair<const char*, const char*> kWhat[] = {
      {"hydro_model", "hydro model of the run (hydro.model)"},
      {"provenance.program", "the program that wrote the run"},
      {"provenance.version", "its version"},
      {"provenance.commit",
       "the git commit it was built from (-dirty: with uncommitted changes; unknown outside git)"},
      {"provenance.build_type", "its CMake build type"},
      {"duration_s", "simulated time"},
      {"window.t0_s", "start of the analysis window (whole wave periods after the ramp)"},
      {"window.t1_s", "end of the analysis window"},
      {"window.wave_periods", "wave periods in the analysis window (0: the whole run)"},
      {"mean_power_w", "mean power absorbed by the PTO over the analysis window"},
      {"energy_absorbed_j", "energy absorbed by the PTO by the end of the run"},
      {"drift_speed_m_s", "drift speed along the wave direction over the analysis window"},
      {"pitch_amplitude_rad", "pitch amplitude over the analysis window"},
      {"heave_amplitude_m", "heave amplitude over the analysis window"},
      {"pitch_rao_rad_per_rad", "pitch amplitude / (k a)"},
      {"heave_rao_m_per_m", "heave amplitude / wave amplitude"},
      {"wave_frequency_hz", "incident wave frequency"},
      {"wavelength_m", "incident wavelength"},
      {"encounter_frequency_hz", "encounter frequency (omega - k U) / 2 pi, U the drift speed"},
      {"pitch_frequency_measured_hz", "pitch frequency from mean up-crossings in the window"},
      {"stokes_drift_m_s", "Stokes surface drift of the incident wave"},
      {"tracer_drift_m_s", "drift speed of the floating tracer markers"},
      {"wave_power_per_metre_w_m", "incident wave power per metre of crest"},
      {"capture_width_ratio", "mean power / (wave power per metre x hull diameter)"},
      {"hull_diameter_m", "hull diameter"},
      {"capture_width_m", "mean power / wave power per metre: the crest width the PTO absorbs"},
      {"initial_position_m", "initial body-origin position, inertial x, y, z"},
      {"initial_position_is_equilibrium",
       "1 when the initial position is the computed calm-water equilibrium"},
      {"window.repeat_periods", "whole repeat periods of the irregular sea in the analysis window"},
      {"window_warning", "why the analysis window is too short to trust its means"},
      {"energy_warning", "why the energy balance says the run's numbers are not to be trusted"},
      {"step_warning",
       "why the time step is too coarse for the means (< 20 steps per wave period)"},
      {"coefficient_warning",
       "why a database model's zero-speed coefficients do not describe the run (encounter "
       "frequency > 5 % off the wave's)"},
      {"status", "partial or interrupted: the run stopped early (error, stopped_at_s)"},
      {"stopped_at_s", "simulated time at which the run stopped"},
      {"error", "why the run stopped"},
      {"samples", "time-series samples written"},
      {"last_sample_s", "time of the last sample written"},
      {"sea_state.type", "incident sea (waves.type)"},
      {"sea_state.discretization", "component frequencies (waves.discretization)"},
      {"sea_state.components", "number of wave components summed"},
      {"sea_state.hs_m", "significant wave height 4 sqrt(m0) of the components"},
      {"sea_state.tp_s", "peak period: the components' frequency of largest spectral density"},
      {"sea_state.te_s", "energy period m-1 / m0 of the components"},
      {"sea_state.wave_power_per_metre_w_m",
       "incident wave power per metre of crest, summed over the components"},
      {"sea_state.repeat_period_s", "the sea repeats after this time (1/df; NaN: no repeat)"},
      {"sea_state.target_hs_m", "significant wave height asked for (waves.hs)"},
      {"sea_state.target_tp_s", "peak period asked for (waves.tp)"},
      {"sea_state.gamma", "JONSWAP peak enhancement factor (waves.gamma)"},
      {"sea_state.seed", "random phase seed (waves.seed)"},
      {"sea_state.spreading", "directional spreading (waves.spreading)"},
      {"sea_state.spreading_s", "cos-2s spreading exponent s (waves.spreading_s)"},
      {"sea_state.file", "wave component file (waves.file)"},
      {"load_means.window_t0_s", "start of the load-mean window"},
      {"load_means.window_t1_s", "end of the load-mean window"},
      {"energy_balance.t0_s", "energy balance: first sample"},
      {"energy_balance.t1_s", "energy balance: last sample"},
      {"energy_balance.pressure_work_j", "work of the pressure loads over the run"},
      {"energy_balance.damping_dissipated_j", "energy dissipated by damping and drag"},
      {"energy_balance.pto_absorbed_j", "energy absorbed by the PTO over the run"},
      {"energy_balance.external_work_j", "work of the external load over the run"},
      {"energy_balance.mechanical_energy_change_j", "change of the mechanical energy"},
      {"energy_balance.balance_error_j",
       "dE_mech - (W_hydro + W_ext - E_pto): the integration's energy error"},
  };
  for (const auto& [k, what] : kWhat)
    if (key == k) return what;
  // load_means.parts.<part>.<field>: the force budget over the analysis window.
  const std::string parts = "load_means.parts.";
  if (key.rfind(parts, 0) == 0) {
    const std::string rest = key.substr(parts.size());
    const auto dot = rest.rfind('.');
    const std::string part = rest.substr(0, dot), field = rest.substr(dot + 1);
    if (field == "applied") return "whether the " + part + " load is applied (else a diagnostic)";
    if (field == "along_waves_n") return "window mean of the " + part + " force along the waves";
    return "window mean of the " + part + " force, inertial " + field.substr(0, 1);
  }
  if (key == "load_means.applied_sum_along_waves_n")
    return "sum of the applied loads' window means along the waves";
  if (key == "load_means.momentum_rate_along_waves_n")
    return "rate of change of the momentum over the window, along the waves";
  if (key == "load_means.closure_error_n")
    return "|sum of the applied loads' means - dP/dt| over the window";
  return "summary.json: " + key;
}

}  // namespace bs::run
