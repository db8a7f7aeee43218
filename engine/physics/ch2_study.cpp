// Chapter 2 power map and bifurcation data; see ch2_study.hpp.
#include "physics/ch2_study.hpp"

#include <mutex>

#include "core/parallel.hpp"
#include "physics/simulation.hpp"

namespace bs {

namespace {

Scenario point_params(const Scenario& base, double lag_deg, double f_hz, int periods, int spp) {
  Scenario p = base;
  p.set("hydro.model", std::string("prescribed"), "ch2-map");
  p.set("hydro.pitch_phase_lag_deg", lag_deg, "ch2-map");
  p.set("waves.frequency_hz", f_hz, "ch2-map");
  p.set("solver.dt", 0.0, "ch2-map");
  p.set("solver.steps_per_period", static_cast<std::int64_t>(spp), "ch2-map");
  p.set("solver.duration", periods / f_hz, "ch2-map");
  return p;
}

// Counts the finished runs and calls opt.progress with them, one call at a time.
class RunCounter {
 public:
  RunCounter(const Ch2Options& opt, std::size_t total) : opt_(opt), total_(total) {}
  void done() {
    if (!opt_.progress) return;
    std::lock_guard<std::mutex> lock(m_);
    opt_.progress(static_cast<double>(++done_), static_cast<double>(total_));
  }

 private:
  const Ch2Options& opt_;
  std::size_t total_, done_ = 0;
  std::mutex m_;
};

}  // namespace

double ch2_mean_power(const Scenario& base, double lag_deg, double f_hz, const Ch2Options& opt) {
  auto model = std::make_shared<const Model>(
      Model::build(point_params(base, lag_deg, f_hz, opt.periods, opt.steps_per_period), "ch2"));
  Simulation sim(model);
  sim.advance_to(model->duration, 0, nullptr);
  const Sample s = sim.sample_at(model->duration);
  return s.energy_absorbed / model->duration;
}

std::vector<Ch2PowerPoint> ch2_power_map(const Scenario& base, const std::vector<double>& lags,
                                         const std::vector<double>& freqs, const Ch2Options& opt) {
  std::vector<Ch2PowerPoint> out(lags.size() * freqs.size());
  RunCounter counter(opt, out.size());
  parallel_for(static_cast<int>(out.size()), opt.threads, [&](int i) {
    const double lag = lags[i / freqs.size()], f = freqs[i % freqs.size()];
    out[i] = {lag, f, ch2_mean_power(base, lag, f, opt)};
    counter.done();
  });
  return out;
}

std::vector<Ch2BifPoint> ch2_bifurcation(const Scenario& base, const std::vector<double>& freqs,
                                         const std::vector<double>& angles, const Ch2Options& opt) {
  const int ns = opt.bif_periods - opt.bif_transient;
  std::vector<std::vector<Ch2BifPoint>> rows(freqs.size() * angles.size());
  RunCounter counter(opt, rows.size());
  parallel_for(static_cast<int>(rows.size()), opt.threads, [&](int i) {
    const double f = freqs[i / angles.size()], a0 = angles[i % angles.size()];
    Scenario p = point_params(base, base.real("hydro.pitch_phase_lag_deg"), f, opt.bif_periods,
                              opt.steps_per_period);
    p.set("pendulum.initial_angle", a0, "ch2-map");
    auto model = std::make_shared<const Model>(Model::build(p, "ch2"));
    Simulation sim(model);
    std::vector<Ch2BifPoint>& row = rows[i];
    // Stroboscopic samples at t = k T (rate = f), after the transient periods.
    sim.advance_to(model->duration, f, [&](const Sample& s) {
      const int k = static_cast<int>(std::lround(s.t * f));
      if (k > opt.bif_transient && static_cast<int>(row.size()) < ns)
        row.push_back({f, a0, k, s.eta7_dot});
    });
    counter.done();
  });
  std::vector<Ch2BifPoint> out;
  for (auto& r : rows) out.insert(out.end(), r.begin(), r.end());
  return out;
}

}  // namespace bs
