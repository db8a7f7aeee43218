// The coupled "weak-scatterer" model inside bs::Simulation (coarse grid): the Case III hull
// released 1 cm below equilibrium in calm water heaves at a natural frequency near the measured
// 0.99 Hz (dissertation model: 0.95 Hz) and decays (radiation damping); the run stays finite;
// the energy bookkeeping closes (mechanical energy change = hydrodynamic + external work minus
// PTO energy); the snapshot carries the source mesh.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/params.hpp"
#include "physics/simulation.hpp"
#include "scene/snapshot.hpp"

namespace bs {
namespace {

Scenario case3_coarse() {
  Scenario p = Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) +
                                   "/assets/scenarios/case3-no-pendulum.toml");
  p.set("hydro.model", std::string("weak-scatterer"));
  p.set("hydro.bim.nodes_per_wavelength", std::int64_t{10});
  p.set("hydro.bim.inner_radius", 0.5);
  p.set("hydro.bim.beach_width", 0.5);
  p.set("hydro.bim.near_spacing", 0.3);
  p.set("hull.radial_sections", std::int64_t{12});
  p.set("hull.vertical_sections", std::int64_t{5});
  return p;
}

TEST(Coupled, CalmWaterHeaveDecay) {
  Scenario p = case3_coarse();
  p.set("waves.amplitude", 0.0);
  p.set("initial.position", std::vector<double>{0.0, 0.0, -0.01});
  p.set("solver.duration", 3.0);
  auto model = std::make_shared<const Model>(Model::build(p, "case3-coarse"));
  Simulation sim(model);
  std::vector<double> t, z;
  const double E0 = sim.mechanical_energy(sim.state().y);
  sim.advance_to(
      3.0, 100.0,
      [&](const Sample& s) {
        t.push_back(s.t);
        z.push_back(s.position.z());
      },
      true);
  // Upward zero crossings of z - z_mean (equilibrium at z = 0 for this hull).
  std::vector<double> up;
  for (size_t i = 1; i < z.size(); ++i)
    if (z[i - 1] < 0 && z[i] >= 0)
      up.push_back(t[i - 1] + (t[i] - t[i - 1]) * -z[i - 1] / (z[i] - z[i - 1]));
  ASSERT_GE(up.size(), 2u);
  const double f = (up.size() - 1) / (up.back() - up.front());
  double amp1 = 0, amp_last = 0;
  for (size_t i = 0; i < z.size(); ++i) {
    if (t[i] < 1.0) amp1 = std::max(amp1, std::abs(z[i]));
    if (t[i] > 2.0) amp_last = std::max(amp_last, std::abs(z[i]));
  }
  std::printf(
      "BIM coarse heave decay: f = %.3f Hz (measured 0.99, dissertation 0.95); |z| "
      "%.4f m in 0-1 s, %.4f m in 2-3 s\n",
      f, amp1, amp_last);
  EXPECT_GT(f, 0.85);
  EXPECT_LT(f, 1.10);
  EXPECT_LT(amp_last, 0.7 * amp1);  // radiation damping takes energy out
  // Energy bookkeeping.
  const VecX& y = sim.state().y;
  const double E1 = sim.mechanical_energy(y);
  const double W = y[StateLayout::W_HYDRO] + y[StateLayout::W_EXT] - y[StateLayout::E_PTO];
  std::printf("energy: dE %.5f J, work %.5f J\n", E1 - E0, W);
  EXPECT_NEAR(E1 - E0, W, 0.02 * std::abs(E0 - E1) + 1e-4);
  // Snapshot: the source mesh and disturbance field.
  FrameSnapshot s = sim.snapshot_at(sim.time());
  EXPECT_GT(s.free_surface.nodes.size(), 100u);
  EXPECT_EQ(s.free_surface.nodes.size(), s.free_surface.sources.size());
  EXPECT_GT(s.free_surface.triangles.size(), 100u);
  EXPECT_FALSE(s.wetted.empty());
  double emax = 0;
  for (double e : s.free_surface.disturbance_eta) emax = std::max(emax, std::abs(e));
  EXPECT_GT(emax, 1e-5);  // radiated waves
}

}  // namespace
}  // namespace bs
