// Free-decay runs and their analysis; see decay.hpp.
#include "hydro/decay.hpp"

#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "geometry/hull.hpp"
#include "hydro/hydrostatics.hpp"
#include "physics/simulation.hpp"

namespace bs::hydro {

DecayResult analyze_decay(const std::vector<double>& t, const std::vector<double>& x, double eq,
                          double min_fraction) {
  DecayResult r;
  r.equilibrium = eq;
  const size_t n = std::min(t.size(), x.size());
  if (n < 5) return r;
  r.initial_offset = x[0] - eq;
  // Peaks of |x - eq| (alternating sign), parabolic interpolation.
  std::vector<double> pk, pkt;
  for (size_t i = 1; i + 1 < n; ++i) {
    const double a = x[i - 1] - eq, b = x[i] - eq, c = x[i + 1] - eq;
    if ((b > a && b >= c) || (b < a && b <= c)) {
      const double den = a - 2 * b + c;
      const double s = den != 0 ? 0.5 * (a - c) / den : 0.0;
      pk.push_back(b - 0.25 * (a - c) * s);
      pkt.push_back(t[i] + s * (t[i + 1] - t[i]));
    }
  }
  const double ref = std::max(std::abs(r.initial_offset), pk.empty() ? 0.0 : std::abs(pk[0]));
  const double floor = min_fraction * ref;
  double tend = t[n - 1];
  for (size_t k = 0; k < pk.size(); ++k)
    if (std::abs(pk[k]) < floor) {
      tend = pkt[k];
      break;
    }
  for (size_t i = 0; i + 1 < n && t[i + 1] <= tend; ++i) {
    const double a = x[i] - eq, b = x[i + 1] - eq;
    if ((a < 0 && b >= 0) || (a > 0 && b <= 0))
      r.crossing_times.push_back(t[i] + a / (a - b) * (t[i + 1] - t[i]));
  }
  r.zero_crossings = static_cast<int>(r.crossing_times.size());
  if (r.zero_crossings >= 2) {
    const double half =
        (r.crossing_times.back() - r.crossing_times.front()) / (r.zero_crossings - 1);
    r.damped_frequency_hz = 1.0 / (2 * half);
  }
  // Log decrement over same-sign peaks one period apart (peaks k and k+2).
  double sum = 0;
  int cnt = 0;
  for (size_t k = 0; k < pk.size(); ++k) {
    if (pkt[k] > tend) break;
    r.peak_values.push_back(pk[k]);
    if (k + 2 < pk.size() && pkt[k + 2] <= tend && pk[k] * pk[k + 2] > 0) {
      sum += std::log(pk[k] / pk[k + 2]);
      ++cnt;
    }
  }
  r.peaks = static_cast<int>(r.peak_values.size());
  if (cnt > 0) {
    r.log_decrement = sum / cnt;
    r.damping_ratio =
        r.log_decrement / std::sqrt(4 * kPi * kPi + r.log_decrement * r.log_decrement);
  }
  r.natural_frequency_hz =
      r.damped_frequency_hz / std::sqrt(std::max(1e-12, 1 - r.damping_ratio * r.damping_ratio));
  return r;
}

void run_decay(DecayRun& run, const Scenario& scenario, const std::string& source, DecayMode mode,
               double amplitude, double duration, double rate_hz, const DecayProgress& progress) {
  Scenario p = scenario;
  p.set("waves.type", std::string("none"), "decay");
  p.set("solver.duration", duration, "decay");
  if (p.real("solver.dt") == 0) {
    // Tp/100 of the scenario's wave, as in the runs.
    p.set("solver.dt", 1.0 / (p.real("waves.frequency_hz") * p.integer("solver.steps_per_period")),
          "decay");
  }
  p.set("pendulum.initial_rate", 0.0, "decay");
  auto eul = p.vec("initial.euler_deg");
  run = DecayRun();
  double eq = 0;
  auto model0 = Model::build(p, source);
  // The resolved start (initial.position may be "auto" or "equilibrium").
  std::vector<double> pos = {model0.init_position.x(), model0.init_position.y(),
                             model0.init_position.z()};
  if (mode == DecayMode::Heave) {
    const geom::PanelMesh& hull = model0.hull.geometry->mesh;
    Mat3 R = quat_from_euler(eul[0] * kDegToRad, eul[1] * kDegToRad, eul[2] * kDegToRad)
                 .toRotationMatrix();
    eq = equilibrium_heave(hull, R, Vec3(pos[0], pos[1], pos[2]), model0.rho, model0.total_mass())
             .heave;
    pos[2] = eq + amplitude;
    run.mode = "heave";
  } else {
    (mode == DecayMode::Pitch ? eul[1] : eul[0]) += amplitude / kDegToRad;
    eq = 0;
    run.mode = mode == DecayMode::Pitch ? "pitch" : "roll";
  }
  run.equilibrium = eq;
  p.set("initial.position", pos, "decay");
  p.set("initial.euler_deg", eul, "decay");
  auto model = std::make_shared<const Model>(Model::build(p, source, &model0));
  Simulation sim(model);
  double next_report = 0;  // the progress every 1 % of the duration
  auto on = [&](const Sample& s) {
    run.t.push_back(s.t);
    run.x.push_back(mode == DecayMode::Heave   ? s.position.z()
                    : mode == DecayMode::Pitch ? s.euler.y()
                                               : s.euler.x());
    if (progress && s.t >= next_report && s.t < duration) {
      progress(s.t, duration);
      next_report = s.t + 0.01 * duration;
    }
  };
  sim.advance_to(duration, rate_hz, on, true);
  if (progress) progress(duration, duration);
  analyze_decay_run(run, source);
}

DecayRun run_decay(const Scenario& scenario, const std::string& source, DecayMode mode,
                   double amplitude, double duration, double rate_hz,
                   const DecayProgress& progress) {
  DecayRun run;
  run_decay(run, scenario, source, mode, amplitude, duration, rate_hz, progress);
  return run;
}

void analyze_decay_run(DecayRun& run, const std::string& source) {
  for (double v : run.x)
    if (!std::isfinite(v))
      throw ModelError(source + ": the decay run diverged (non-finite " + run.mode +
                       "); try a smaller solver.dt or a smaller --amplitude");
  run.result = analyze_decay(run.t, run.x, run.equilibrium);
}

}  // namespace bs::hydro
