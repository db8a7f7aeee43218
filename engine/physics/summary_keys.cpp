// The summary keys; see summary_keys.hpp.
#include "physics/summary_keys.hpp"

#include <algorithm>
#include <cmath>

#include "core/json.hpp"
#include "core/version.hpp"

namespace bs {

namespace {

using S = const SummaryOf&;
using K = SummaryKey;

Json none() {
  return Json(Json::value_t::discarded);
}
Json num(double x) {
  return json_number(x);
}
Json text_or_none(const std::string& s) {
  return s.empty() ? none() : Json(s);
}
const Model& model(S s) {
  return s.run.model();
}
double wave_power(S s) {
  return model(s).waves.power_per_metre(model(s).rho);
}
double diameter(S s) {
  return 2 * model(s).hull.radius;
}
// A motion amplitude over the wave's has a meaning for one frequency only (null otherwise).
Json rao(S s, double amplitude, double wave) {
  const Waves& w = model(s).waves;
  if (w.irregular()) return nullptr;
  return num(w.enabled() ? amplitude / wave : 0.0);
}

// The incident sea of an irregular run: what it was built from and what the components give.
Json sea(S s, Json v) {
  return model(s).waves.irregular() ? v : none();
}
bool from_file(S s) {
  return model(s).sea.type == "spectrum-file";
}
Json spectrum(S s, Json v) {
  return from_file(s) ? none() : sea(s, std::move(v));
}
// Peak: the largest spectral density a^2 / (2 df) of the components grouped by frequency.
double peak_period(const Waves& w) {
  std::vector<std::pair<double, double>> byf;  // (f, energy density)
  for (const auto& c : w.components()) {
    const double e = 0.5 * c.amplitude * c.amplitude / (c.bandwidth_hz > 0 ? c.bandwidth_hz : 1);
    auto it = std::find_if(byf.begin(), byf.end(),
                           [&](const auto& p) { return p.first == c.frequency_hz(); });
    if (it == byf.end())
      byf.emplace_back(c.frequency_hz(), e);
    else
      it->second += e;
  }
  double fp = 0, best = -1;
  for (const auto& [f, e] : byf)
    if (e > best) best = e, fp = f;
  return fp > 0 ? 1 / fp : 0.0;
}

// The force budget over the analysis window (RunAnalysis::mean_load_parts).
Vec3 along_waves(S s) {
  const Vec2 d = model(s).waves.direction();
  return Vec3(d.x(), d.y(), 0);
}
Json load(S s, double v) {
  return s.run.mean_load_parts().empty() ? none() : num(v);
}
Vec3 applied_sum(S s) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k < s.run.mean_load_parts().size(); ++k)
    if (s.run.mean_load_parts()[k].applied) sum += s.run.load_mean(k);
  return sum;
}
Vec3 part_mean(S s) {
  return s.run.load_mean(s.part);
}

std::vector<K> run_keys() {
  return {
      {"status", "", "partial or interrupted: the run stopped early (error, stopped_at_s)",
       K::stopped, [](S s) { return Json(s.stop->status); }},
      {"stopped_at_s", "s", "simulated time at which the run stopped", K::stopped,
       [](S s) { return num(s.stop->t); }},
      {"error", "", "why the run stopped", K::stopped, [](S s) { return Json(s.stop->error); }},
      {"hydro_model", "", "hydro model of the run (hydro.model)", K::both,
       [](S s) { return Json(model(s).hydro_model); }},
      {"duration_s", "s", "simulated time", K::both, [](S s) { return num(s.run.duration()); }},
      {"samples", "", "time-series samples written", K::stopped,
       [](S s) { return Json(s.stop->samples); }},
      {"last_sample_s", "s", "time of the last sample written", K::stopped,
       [](S s) { return num(s.stop->last_sample); }},
      {"window.t0_s", "s", "start of the analysis window (whole wave periods after the ramp)",
       K::complete, [](S s) { return num(s.run.window().t0); }},
      {"window.t1_s", "s", "end of the analysis window", K::complete,
       [](S s) { return num(s.run.window().t1); }},
      {"window.wave_periods", "", "wave periods in the analysis window (0: the whole run)",
       K::complete, [](S s) { return Json(s.run.window().periods); }},
      {"window.repeat_periods", "",
       "whole repeat periods of the irregular sea in the analysis window", K::complete,
       [](S s) { return sea(s, s.run.window().repeat_periods); }},
      {"window_warning", "", "why the analysis window is too short to trust its means", K::complete,
       [](S s) { return text_or_none(s.run.window().warning); }},
      {"energy_warning", "", "why the energy balance says the run's numbers are not to be trusted",
       K::complete, [](S s) { return text_or_none(s.run.energy_warning()); }},
      {"step_warning", "",
       "why the time step is too coarse for the means (< 20 steps per wave period)", K::complete,
       [](S s) { return text_or_none(s.run.step_warning()); }},
      {"coefficient_warning", "",
       "why a database model's zero-speed coefficients do not describe the run (encounter "
       "frequency > 5 % off the wave's)",
       K::complete, [](S s) { return text_or_none(s.run.coefficient_warning()); }},
      {"mean_power_w", "W", "mean power absorbed by the PTO over the analysis window", K::complete,
       [](S s) { return num(s.run.mean_power()); }},
      {"energy_absorbed_j", "J", "energy absorbed by the PTO by the end of the run", K::complete,
       [](S s) { return num(s.run.energy_absorbed()); }},
      {"drift_speed_m_s", "m/s", "drift speed along the wave direction over the analysis window",
       K::complete, [](S s) { return num(s.run.drift_speed()); }},
      {"pitch_amplitude_rad", "rad", "pitch amplitude over the analysis window", K::complete,
       [](S s) { return num(s.run.pitch_amplitude()); }},
      {"heave_amplitude_m", "m", "heave amplitude over the analysis window", K::complete,
       [](S s) { return num(s.run.heave_amplitude()); }},
      {"pitch_rao_rad_per_rad", "rad/rad", "pitch amplitude / (k a)", K::complete,
       [](S s) {
         const Waves& w = model(s).waves;
         return rao(s, s.run.pitch_amplitude(), w.k() * w.amplitude());
       }},
      {"heave_rao_m_per_m", "m/m", "heave amplitude / wave amplitude", K::complete,
       [](S s) { return rao(s, s.run.heave_amplitude(), model(s).waves.amplitude()); }},
      {"wave_frequency_hz", "Hz", "incident wave frequency", K::complete,
       [](S s) { return num(model(s).wave_spec.frequency_hz); }},
      {"wavelength_m", "m", "incident wavelength", K::complete,
       [](S s) { return num(model(s).waves.wavelength()); }},
      {"encounter_frequency_hz", "Hz",
       "encounter frequency (omega - k U) / 2 pi, U the drift speed", K::complete,
       [](S s) { return num(s.run.encounter_frequency_hz()); }},
      {"pitch_frequency_measured_hz", "Hz", "pitch frequency from mean up-crossings in the window",
       K::complete, [](S s) { return num(s.run.pitch_frequency_measured_hz()); }},
      {"stokes_drift_m_s", "m/s", "Stokes surface drift of the incident wave", K::complete,
       [](S s) { return num(model(s).waves.stokes_drift(0.0)); }},
      {"tracer_drift_m_s", "m/s", "drift speed of the floating tracer markers", K::complete,
       [](S s) { return model(s).marker_count > 0 ? num(s.run.tracer_drift()) : none(); }},
      {"wave_power_per_metre_w_m", "W/m", "incident wave power per metre of crest", K::complete,
       [](S s) { return num(wave_power(s)); }},
      {"capture_width_ratio", "", "mean power / (wave power per metre x hull diameter)",
       K::complete,
       [](S s) {
         const double pw = wave_power(s);
         return num(pw > 0 ? s.run.mean_power() / (pw * diameter(s)) : 0.0);
       }},
      {"capture_width_m", "m", "mean power / wave power per metre: the crest width the PTO absorbs",
       K::complete,
       [](S s) {
         const double pw = wave_power(s);
         return num(pw > 0 ? s.run.mean_power() / pw : 0.0);
       }},
  };
}

std::vector<K> sea_state_keys() {
  return {
      {"sea_state.type", "", "incident sea (waves.type)", K::complete,
       [](S s) { return sea(s, model(s).sea.type); }},
      {"sea_state.discretization", "", "component frequencies (waves.discretization)", K::complete,
       [](S s) { return sea(s, model(s).sea.discretization); }},
      {"sea_state.components", "", "number of wave components summed", K::complete,
       [](S s) { return sea(s, model(s).waves.components().size()); }},
      {"sea_state.hs_m", "m", "significant wave height 4 sqrt(m0) of the components", K::complete,
       [](S s) { return sea(s, num(4 * std::sqrt(model(s).waves.moment(0)))); }},
      {"sea_state.tp_s", "s", "peak period: the components' frequency of largest spectral density",
       K::complete, [](S s) { return sea(s, num(peak_period(model(s).waves))); }},
      {"sea_state.te_s", "s", "energy period m-1 / m0 of the components", K::complete,
       [](S s) {
         const double m0 = model(s).waves.moment(0), mm1 = model(s).waves.moment(-1);
         return sea(s, num(m0 > 0 ? mm1 / m0 : 0.0));
       }},
      {"sea_state.wave_power_per_metre_w_m", "W/m",
       "incident wave power per metre of crest, summed over the components", K::complete,
       [](S s) { return sea(s, num(wave_power(s))); }},
      {"sea_state.repeat_period_s", "s", "the sea repeats after this time (1/df; NaN: no repeat)",
       K::complete,
       [](S s) {
         const double tr = model(s).sea.repeat_period;
         return sea(s, tr > 0 ? num(tr) : Json(nullptr));
       }},
      {"sea_state.target_hs_m", "m", "significant wave height asked for (waves.hs)", K::complete,
       [](S s) { return spectrum(s, num(model(s).sea.target_hs)); }},
      {"sea_state.target_tp_s", "s", "peak period asked for (waves.tp)", K::complete,
       [](S s) { return spectrum(s, num(model(s).sea.target_tp)); }},
      {"sea_state.gamma", "", "JONSWAP peak enhancement factor (waves.gamma)", K::complete,
       [](S s) { return spectrum(s, num(model(s).sea.gamma)); }},
      {"sea_state.seed", "", "random phase seed (waves.seed)", K::complete,
       [](S s) { return spectrum(s, model(s).sea.seed); }},
      {"sea_state.spreading", "", "directional spreading (waves.spreading)", K::complete,
       [](S s) { return spectrum(s, model(s).sea.spreading); }},
      {"sea_state.spreading_s", "", "cos-2s spreading exponent s (waves.spreading_s)", K::complete,
       [](S s) { return spectrum(s, num(model(s).sea.spreading_s)); }},
      {"sea_state.file", "", "wave component file (waves.file)", K::complete,
       [](S s) { return from_file(s) ? sea(s, model(s).sea.file) : none(); }},
      {"hull_diameter_m", "m", "hull diameter", K::complete, [](S s) { return num(diameter(s)); }},
      {"initial_position_m", "m", "initial body-origin position, inertial x, y, z", K::complete,
       [](S s) {
         const Vec3& p = model(s).init_position;
         return Json::array({num(p.x()), num(p.y()), num(p.z())});
       }},
      {"initial_position_is_equilibrium", "",
       "1 when the initial position is the computed calm-water equilibrium", K::complete,
       [](S s) { return Json(model(s).init_at_equilibrium); }},
  };
}

std::vector<K> balance_keys() {
  return {
      {"energy_balance.t0_s", "s", "energy balance: first sample", K::complete,
       [](S s) { return num(s.run.first_sample().t); }},
      {"energy_balance.t1_s", "s", "energy balance: last sample", K::complete,
       [](S s) { return num(s.run.last_sample().t); }},
      {"energy_balance.pressure_work_j", "J", "work of the pressure loads over the run",
       K::complete, [](S s) { return num(s.run.run_energy_balance().pressure_work); }},
      {"energy_balance.damping_dissipated_j", "J", "energy dissipated by damping and drag",
       K::complete, [](S s) { return num(s.run.run_energy_balance().damping_dissipated); }},
      {"energy_balance.pto_absorbed_j", "J", "energy absorbed by the PTO over the run", K::complete,
       [](S s) { return num(s.run.run_energy_balance().pto_absorbed); }},
      {"energy_balance.external_work_j", "J", "work of the external load over the run", K::complete,
       [](S s) { return num(s.run.run_energy_balance().external_work); }},
      {"energy_balance.mechanical_energy_change_j", "J", "change of the mechanical energy",
       K::complete, [](S s) { return num(s.run.run_energy_balance().mechanical_energy_change); }},
      {"energy_balance.balance_error_j", "J",
       "dE_mech - (W_hydro + W_ext - E_pto): the integration's energy error", K::complete,
       [](S s) { return num(s.run.run_energy_balance().error); }},
      {"load_means.window_t0_s", "s", "start of the load-mean window", K::complete,
       [](S s) { return load(s, s.run.window_start().t); }},
      {"load_means.window_t1_s", "s", "end of the load-mean window", K::complete,
       [](S s) { return load(s, s.run.window_end().t); }},
      {"load_means.parts.*.applied", "", "whether the * load is applied (else a diagnostic)",
       K::complete, [](S s) { return Json(s.run.mean_load_parts()[s.part].applied); }},
      {"load_means.parts.*.x_n", "N", "window mean of the * force, inertial x", K::complete,
       [](S s) { return num(part_mean(s).x()); }},
      {"load_means.parts.*.y_n", "N", "window mean of the * force, inertial y", K::complete,
       [](S s) { return num(part_mean(s).y()); }},
      {"load_means.parts.*.z_n", "N", "window mean of the * force, inertial z", K::complete,
       [](S s) { return num(part_mean(s).z()); }},
      {"load_means.parts.*.along_waves_n", "N", "window mean of the * force along the waves",
       K::complete, [](S s) { return num(part_mean(s).dot(along_waves(s))); }},
      {"load_means.applied_sum_along_waves_n", "N",
       "sum of the applied loads' window means along the waves", K::complete,
       [](S s) { return load(s, applied_sum(s).dot(along_waves(s))); }},
      {"load_means.momentum_rate_along_waves_n", "N",
       "rate of change of the momentum over the window, along the waves", K::complete,
       [](S s) { return load(s, s.run.momentum_rate().dot(along_waves(s))); }},
      {"load_means.closure_error_n", "N",
       "|sum of the applied loads' means - dP/dt| over the window", K::complete,
       [](S s) { return load(s, (applied_sum(s) - s.run.momentum_rate()).norm()); }},
      // Last, so that the sweep table's leading columns stay as they were.
      {"provenance.program", "", "the program that wrote the run", K::both,
       [](S) { return Json(provenance().program); }},
      {"provenance.version", "", "its version", K::both,
       [](S) { return Json(provenance().version); }},
      {"provenance.commit", "",
       "the git commit it was built from (-dirty: with uncommitted changes; unknown outside git)",
       K::both, [](S) { return Json(provenance().commit); }},
      {"provenance.build_type", "", "its CMake build type", K::both,
       [](S) { return Json(provenance().build_type); }},
      {"window_ends", "",
       "how the states at the window ends were obtained: exact (the solver's) or interpolated "
       "between recorded samples",
       K::complete, [](S s) { return text_or_none(s.run.window_ends_how()); }},
      {"explorer_changes", "",
       "the explorer's live changes since the last reset, each with its time t (s), key and value "
       "(written by Save recording)",
       K::complete, nullptr},
  };
}

bool carries(const K& k, const RunStop* stop) {
  return k.get && (k.in == K::both || (k.in == K::stopped) == (stop != nullptr));
}

bool is_part_key(const K& k) {
  return std::string(k.key).find(".*.") != std::string::npos;
}

// Puts v at the dotted key ("*" read as `part`), making the nested objects on the way.
void put(Json& j, const std::string& key, const std::string& part, Json v) {
  if (v.is_discarded()) return;
  Json* at = &j;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    std::string name = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (name == "*") name = part;
    if (dot == std::string::npos) {
      (*at)[name] = std::move(v);
      return;
    }
    at = &(*at)[name];
    start = dot + 1;
  }
}

// Whether `key` (no array index) names entry k; `part` gets the name a "*" stands for.
bool matches(const K& k, const std::string& key, std::string& part) {
  const std::string pattern = k.key;
  const std::size_t star = pattern.find('*');
  if (star == std::string::npos) return key == pattern;
  const std::string head = pattern.substr(0, star), tail = pattern.substr(star + 1);
  if (key.size() <= head.size() + tail.size() || key.compare(0, head.size(), head) != 0 ||
      key.compare(key.size() - tail.size(), tail.size(), tail) != 0)
    return false;
  part = key.substr(head.size(), key.size() - head.size() - tail.size());
  return part.find('.') == std::string::npos;
}

// "initial_position_m" for "initial_position_m[2]": an array element is described by its array.
std::string array_key(const std::string& key) {
  if (key.empty() || key.back() != ']') return key;
  const auto open = key.rfind('[');
  return open == std::string::npos ? key : key.substr(0, open);
}

const K* find(const std::string& raw, std::string& part) {
  const std::string key = array_key(raw);
  for (const auto& k : summary_keys())
    if (matches(k, key, part)) return &k;
  return nullptr;
}

}  // namespace

const std::vector<SummaryKey>& summary_keys() {
  static const std::vector<SummaryKey> keys = [] {
    std::vector<SummaryKey> all = run_keys();
    for (auto&& part : {sea_state_keys(), balance_keys()})
      all.insert(all.end(), part.begin(), part.end());
    return all;
  }();
  return keys;
}

Json make_summary(const RunAnalysis& run, const RunStop* stop) {
  Json j = Json::object();
  const auto& keys = summary_keys();
  const auto& parts = run.mean_load_parts();
  for (std::size_t i = 0; i < keys.size();) {
    // A run of "*" keys: every field of the first load part, then of the next, ...
    const bool per_part = is_part_key(keys[i]);
    std::size_t end = i + 1;
    while (per_part && end < keys.size() && is_part_key(keys[end])) ++end;
    for (std::size_t p = 0; p < (per_part ? parts.size() : 1); ++p)
      for (std::size_t k = i; k < end; ++k)
        if (carries(keys[k], stop))
          put(j, keys[k].key, per_part ? parts[p].name : "", keys[k].get({run, stop, p}));
    i = end;
  }
  return j;
}

const SummaryKey* find_summary_key(const std::string& key) {
  std::string part;
  return find(key, part);
}

std::string summary_unit(const std::string& key) {
  const SummaryKey* k = find_summary_key(key);
  return k ? k->unit : "";
}

std::string summary_description(const std::string& key) {
  std::string part;
  const SummaryKey* k = find(key, part);
  if (!k) return "summary.json: " + key;
  std::string what = k->description;
  if (const auto star = what.find('*'); star != std::string::npos) what.replace(star, 1, part);
  return what;
}

}  // namespace bs
