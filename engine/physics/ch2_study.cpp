// Chapter 2 power map and bifurcation data; see ch2_study.hpp.
#include "physics/ch2_study.hpp"

#include <limits>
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

void ch2_power_map(std::vector<Ch2PowerPoint>& out, const Scenario& base,
                   const std::vector<double>& lags, const std::vector<double>& freqs,
                   const Ch2Options& opt) {
  out.clear();
  for (double lag : lags)
    for (double f : freqs) out.push_back({lag, f, std::numeric_limits<double>::quiet_NaN()});
  RunCounter counter(opt, out.size());
  parallel_for(static_cast<int>(out.size()), opt.threads, [&](int i) {
    Ch2PowerPoint& p = out[i];
    p.mean_power = ch2_mean_power(base, p.lag_deg, p.frequency_hz, opt);
    p.done = true;
    counter.done();
  });
}

std::vector<Ch2PowerPoint> ch2_power_map(const Scenario& base, const std::vector<double>& lags,
                                         const std::vector<double>& freqs, const Ch2Options& opt) {
  std::vector<Ch2PowerPoint> out;
  ch2_power_map(out, base, lags, freqs, opt);
  return out;
}

void ch2_bifurcation(std::vector<Ch2BifRun>& out, const Scenario& base,
                     const std::vector<double>& freqs, const std::vector<double>& angles,
                     const Ch2Options& opt) {
  const int ns = opt.bif_periods - opt.bif_transient;
  out.clear();
  for (double f : freqs)
    for (double a0 : angles) out.push_back({f, a0});
  RunCounter counter(opt, out.size());
  parallel_for(static_cast<int>(out.size()), opt.threads, [&](int i) {
    Ch2BifRun& run = out[i];
    const double f = run.frequency_hz, a0 = run.initial_angle;
    Scenario p = point_params(base, base.real("hydro.pitch_phase_lag_deg"), f, opt.bif_periods,
                              opt.steps_per_period);
    p.set("pendulum.initial_angle", a0, "ch2-map");
    auto model = std::make_shared<const Model>(Model::build(p, "ch2"));
    Simulation sim(model);
    // Stroboscopic samples at t = k T (rate = f), after the transient periods.
    sim.advance_to(model->duration, f, [&](const Sample& s) {
      const int k = static_cast<int>(std::lround(s.t * f));
      if (k > opt.bif_transient && static_cast<int>(run.samples.size()) < ns)
        run.samples.push_back({f, a0, k, s.eta7_dot});
    });
    run.done = true;
    counter.done();
  });
}

std::vector<Ch2BifPoint> ch2_bifurcation_samples(const std::vector<Ch2BifRun>& runs) {
  std::vector<Ch2BifPoint> out;
  for (const auto& r : runs)
    if (r.done) out.insert(out.end(), r.samples.begin(), r.samples.end());
  return out;
}

std::vector<Ch2BifPoint> ch2_bifurcation(const Scenario& base, const std::vector<double>& freqs,
                                         const std::vector<double>& angles, const Ch2Options& opt) {
  std::vector<Ch2BifRun> runs;
  ch2_bifurcation(runs, base, freqs, angles, opt);
  return ch2_bifurcation_samples(runs);
}

}  // namespace bs
