// Tests of engine/physics/simulation: state honesty. A State saved at any accepted step and set
// into a fresh Simulation continues bit for bit, for every hydro model in the registry (the
// program links all of them; a model added later is covered without touching this file), with
// the clutch slipping and locking on the way; and a State handed to another model of the same run
// (a live change) restarts the multistep history and re-evaluates the clutch.
#include "physics/simulation.hpp"

#include <gtest/gtest.h>

#include "physics/hydro_registry.hpp"
#include "test_util.hpp"

using namespace bs;
using namespace bs::test;

namespace {

// The default buoy on a coarse discretization, so the weak-scatterer model runs in seconds.
Scenario coarse(const std::string& model) {
  Scenario p = scenario("default.toml");
  p.set("hydro.model", model);
  p.apply_override("hull.radial_sections=8");
  p.apply_override("hull.vertical_sections=4");
  p.apply_override("hydro.bim.nodes_per_wavelength=10");
  p.apply_override("hydro.bim.inner_radius=0.5");
  p.apply_override("hydro.bim.beach_width=0.5");
  p.apply_override("hydro.bim.near_spacing=0.3");
  p.apply_override("pto.torque=0.05");  // low enough that the clutch slips within the run
  // The cummins model runs from the shipped hull's database.
  if (model == "cummins")
    p.set("hydro.database", std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/databases/case3-hull.h5");
  return p;
}

// Runs to t1, saves, runs on to t2; a fresh Simulation set to the saved State runs to t2 too.
void expect_restore_bit_for_bit(const Scenario& p, double t1, double t2) {
  auto model = model_of(p);
  Simulation a(model);
  a.advance_to(t1, 0, nullptr);
  const State saved = a.state();
  const long events_at_save = a.counters().events;
  a.advance_to(t2, 0, nullptr);
  // The restored run must meet a clutch event of its own (slip or lock) after the save; with no
  // water ("none": vacuum and gravity) nothing swings the pendulum.
  if (p.text("hydro.model") != "none")
    EXPECT_GT(a.counters().events, events_at_save)
        << p.text("hydro.model") << ": no clutch event between " << t1 << " and " << t2 << " s";
  Simulation b(model);
  b.set_state(saved);
  b.advance_to(t2, 0, nullptr);
  ASSERT_EQ(a.state().t, b.state().t);
  ASSERT_EQ(a.state().y.size(), b.state().y.size());
  EXPECT_TRUE((a.state().y.array() == b.state().y.array()).all())
      << p.text("hydro.model") << ": largest difference "
      << (a.state().y - b.state().y).cwiseAbs().maxCoeff();
  EXPECT_EQ(a.state().mode, b.state().mode);
  EXPECT_EQ(a.state().step, b.state().step);
}

}  // namespace

TEST(Simulation, SavedStateReproducesRunBitForBitForEveryHydroModel) {
  ASSERT_GE(hydro_models().size(), 4u);
  for (const auto& info : hydro_models()) {
    SCOPED_TRACE(info.name);
    const bool slow = info.name == "weak-scatterer";
    expect_restore_bit_for_bit(coarse(info.name), slow ? 1.2 : 2.0, slow ? 2.4 : 4.0);
  }
}

TEST(Simulation, SavedStateReproducesRunWithTheReuseSolver) {
  Scenario p = coarse("weak-scatterer");
  p.apply_override("hydro.bim.solver=\"reuse\"");
  expect_restore_bit_for_bit(p, 1.2, 2.4);
}

TEST(Simulation, SavedStateReproducesTheDefaultScenario) {
  expect_restore_bit_for_bit(scenario("default.toml"), 4.0, 8.0);
}

TEST(Simulation, SavedStateReproducesRunWithInterpolatedEventLoads) {
  Scenario p = coarse("froude-krylov");
  p.apply_override("solver.event_hydro=\"interpolated\"");
  expect_restore_bit_for_bit(p, 2.0, 4.0);
}

TEST(Simulation, SavedStateReproducesRunWithTheMixedPrecisionSolver) {
  Scenario p = coarse("weak-scatterer");
  p.apply_override("hydro.bim.solver=\"mixed\"");
  expect_restore_bit_for_bit(p, 1.2, 2.4);
}

// Clutch events with the hydro loads interpolated between the step's own evaluations
// (solver.event_hydro = interpolated): no model evaluation at event probes and RK4 stages, and
// a difference from the evaluated loads that is a small part of the time-step error itself
// (default Case I scenario, froude-krylov model, 8 s with the pendulum slipping and locking).
TEST(Simulation, InterpolatedEventLoadsSaveEvaluationsWithinTheTimeStepError) {
  auto run = [](const std::string& mode, int steps_per_period, double* evals_per_step) {
    Scenario p = scenario("default.toml");
    p.apply_override("solver.event_hydro=\"" + mode + "\"");
    p.set("solver.steps_per_period", static_cast<long>(steps_per_period));
    Simulation sim(model_of(p));
    EXPECT_EQ(sim.interpolates_events(), mode == "interpolated");
    sim.advance_to(8.0, 0, nullptr);
    const Simulation::Counters& n = sim.counters();
    EXPECT_GT(n.events, 5) << mode;
    *evals_per_step = static_cast<double>(n.evaluations) / static_cast<double>(n.steps);
    if (mode == "evaluated") {
      EXPECT_EQ(n.interpolated, 0);
    } else {
      EXPECT_GT(n.interpolated, 0);
    }
    return sim.state().y[StateLayout::E_PTO];
  };
  double ev_fine = 0, ev_coarse = 0, in_fine = 0;
  const double e_fine = run("evaluated", 200, &ev_fine);
  const double e_coarse = run("evaluated", 100, &ev_coarse);
  const double i_fine = run("interpolated", 200, &in_fine);
  // Event probes and RK4 restarts evaluate the model; interpolated: two evaluations per restart
  // step, one per AB4 step.
  EXPECT_LT(in_fine - 1.0, 0.5 * (ev_fine - 1.0))
      << "evaluations per step " << ev_fine << " / " << in_fine;
  const double step_error = std::abs(e_fine - e_coarse);
  EXPECT_LT(std::abs(i_fine - e_fine), 0.1 * step_error)
      << "PTO energy evaluated " << e_fine << " J, interpolated " << i_fine << " J, at T/100 "
      << e_coarse << " J";
  EXPECT_LT(std::abs(i_fine - e_fine), 1e-3 * e_fine);
}

// The weak-scatterer model (expensive) interpolates by default; the others evaluate.
TEST(Simulation, EventLoadsAreInterpolatedByDefaultOnlyForExpensiveModels) {
  EXPECT_TRUE(Simulation(model_of(coarse("weak-scatterer"))).interpolates_events());
  EXPECT_FALSE(Simulation(model_of(coarse("froude-krylov"))).interpolates_events());
}

TEST(Simulation, AdoptedStateRestartsHistoryAndReevaluatesTheClutch) {
  Scenario p = coarse("froude-krylov");
  auto model = model_of(p);
  Simulation a(model);
  a.advance_to(3.0, 0, nullptr);
  State s = a.state();
  ASSERT_FALSE(s.history.empty());
  // A clutch that cannot hold anything: a locked pendulum must slip, a slipping one keeps
  // slipping in the direction of its rate.
  p.apply_override("pto.torque=0.0");
  Simulation b(model_of(p));
  b.adopt_state(s);
  EXPECT_TRUE(b.state().history.empty());
  EXPECT_EQ(b.state().mode, ClutchMode::Slipping);
  if (s.mode == ClutchMode::Slipping) {
    EXPECT_EQ(b.state().slip_dir, s.slip_dir);
  }
  EXPECT_EQ(b.state().pto_torque, 0.0);  // -torque * dir with torque 0
  EXPECT_TRUE((b.state().y.array() == s.y.array()).all());
}

// The drawn hull comes from [hull] for every model: a mesh file's own faces (here the golden
// spar) under each registered model, the finer procedural hemisphere otherwise.
TEST(Simulation, DrawnHullComesFromTheHullSectionForEveryModel) {
  for (const auto& info : hydro_models()) {
    SCOPED_TRACE(info.name);
    // cummins needs a database of this very hull (it refuses the shipped hull's for a spar:
    // CumminsModel's displacement check); its snapshot is Simulation's, as every model's.
    if (info.name == "cummins") continue;
    Scenario p = coarse(info.name);
    p.set("hull.shape", std::string("mesh"));
    p.set("hull.file", std::string(BUOYSCOPE_SOURCE_DIR) + "/tests/golden/meshes/spar.obj");
    auto model = model_of(p);
    Simulation sim(model);
    const FrameSnapshot s = sim.snapshot_at(0.0);
    ASSERT_TRUE(s.hull);
    EXPECT_EQ(s.hull.get(), model->hull.geometry->drawn.get());
    size_t tris = 0;
    for (const auto& f : model->hull.geometry->mesh.faces) tris += f.size() - 2;
    EXPECT_EQ(s.hull->triangles.size(), tris);
    EXPECT_EQ(s.hull->vertices.size(), model->hull.geometry->mesh.vertices.size());
  }
  Simulation sim(model_of(scenario("default.toml")));
  const FrameSnapshot s = sim.snapshot_at(0.0);
  ASSERT_TRUE(s.hull);
  EXPECT_GT(s.hull->triangles.size(), 2 * 16 * 9u);  // finer than the 16 x 9 panels
}

// An irregular directional sea with every hydro model: the run reproduces from a saved State,
// the snapshot's wave descriptor is the model's incident field (the renderer draws the same sea
// to the horizon), and a free-surface solution sits on the summed incident elevation.
TEST(Simulation, IrregularSeaWorksWithEveryHydroModel) {
  for (const auto& info : hydro_models()) {
    SCOPED_TRACE(info.name);
    Scenario p = coarse(info.name);
    p.set("waves.type", std::string("jonswap"));
    p.set("waves.components", std::int64_t{12});
    p.set("waves.spreading", std::string("cos2s"));
    p.set("waves.ramp_periods", 0.3);
    const bool slow = info.name == "weak-scatterer";
    expect_restore_bit_for_bit(p, slow ? 0.3 : 1.0, slow ? 0.5 : 2.0);
    auto model = model_of(p);
    ASSERT_EQ(model->waves.components().size(), 12u);
    Simulation sim(model);
    sim.advance_to(slow ? 0.4 : 2.0, 0, nullptr);
    const double t = sim.time();
    const FrameSnapshot s = sim.snapshot_at(t);
    ASSERT_EQ(s.waves.components.size(), 12u);
    for (const Vec2& x : {Vec2(0.3, -0.2), Vec2(-40.0, 25.0), Vec2(900.0, 0.0)})
      EXPECT_NEAR(s.waves.elevation(x.x(), x.y()), model->waves.elevation(x.x(), x.y(), t), 1e-12);
    for (const auto& n : s.free_surface.nodes)
      ASSERT_NEAR(n.z(), model->waves.elevation(n.x(), n.y(), t), 1e-12);
    EXPECT_TRUE(std::isfinite(sim.sample_at(t).position.norm()));
  }
}
