// The live run on a worker thread (session/live_run.hpp) and the session on it. References: a
// synchronous Session (and Simulation) with the same changes at the same times, sample for
// sample and frame for frame (bit-identical: the worker takes the same solver steps); the worker
// never runs past its horizon; a live change drops what was computed after the shown frame and a
// restart drops everything. Run under ThreadSanitizer by scripts/sanitize thread.
#include "session/live_run.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "core/error.hpp"
#include "session/session.hpp"

using namespace bs;
using namespace bs::ui;

namespace {

constexpr double kFps = 30;

Scenario scenario() {
  return Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
}

std::shared_ptr<const Model> model_of(const Scenario& p) {
  return std::make_shared<const Model>(Model::build(p, "default.toml"));
}

void expect_same(const std::vector<Sample>& a, const std::vector<Sample>& b, double t_max) {
  size_t n = 0;
  while (n < a.size() && a[n].t <= t_max) ++n;
  ASSERT_GE(b.size(), n);
  ASSERT_GT(n, 10u);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(a[i].t, b[i].t) << i;
    EXPECT_EQ(a[i].position, b[i].position) << a[i].t;
    EXPECT_EQ(a[i].eta7, b[i].eta7) << a[i].t;
    EXPECT_EQ(a[i].energy_absorbed, b[i].energy_absorbed) << a[i].t;
    EXPECT_EQ(a[i].pto_torque, b[i].pto_torque) << a[i].t;
  }
}

}  // namespace

TEST(LiveRun, SameSamplesAndFramesAsASynchronousRun) {
  const Scenario p = scenario();
  const auto model = model_of(p);
  LiveRun live(model, kFps, 0.5);
  ASSERT_TRUE(live.wait_for(2.0));
  Session sync(p);
  sync.advance_to(2.0);
  expect_same(sync.samples(), live.all_samples(), 2.0);
  // Frame k at exactly k / fps, as `simulate --record` stores it.
  Simulation sim(model);
  for (long k : {0L, 1L, 17L, 60L}) {
    const double tk = static_cast<double>(k) / kFps;
    sim.advance_to(tk, 0, {});
    const FrameSnapshot want = sim.snapshot_at(tk);
    LiveFrame f;
    ASSERT_TRUE(live.frame_at(tk, f));
    EXPECT_EQ(f.snap.t, tk);
    EXPECT_EQ(f.snap.position, want.position) << k;
    EXPECT_EQ(f.snap.orientation.coeffs(), want.orientation.coeffs()) << k;
    EXPECT_EQ(f.snap.eta7, want.eta7) << k;
    EXPECT_GE(f.state.t, tk - 1e-9);
    EXPECT_LT(f.state.t, tk + sim.dt() + 1e-12);
  }
}

TEST(LiveRun, StopsAtItsHorizon) {
  LiveRun live(model_of(scenario()), kFps, 0.4);
  ASSERT_TRUE(live.wait_for(0.4));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_LE(live.computed(), 0.4 + 1e-12);  // waits: the next frame is past the horizon
  live.set_horizon(0.5);                    // the display moved: 0.5 + 0.4 ahead
  ASSERT_TRUE(live.wait_for(0.9));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_LE(live.computed(), 0.9 + 1e-12);
  EXPECT_EQ(live.frames(), 28);  // frames 0 .. 27 (t = 0.9)
}

TEST(LiveRun, LiveChangeDropsWhatFollowsAndEqualsASynchronousChange) {
  Scenario p = scenario();
  LiveRun live(model_of(p), kFps, 3.0);
  ASSERT_TRUE(live.wait_for(3.0));
  Scenario q = p;
  q.set("pto.torque", 0.5 * p.real("pto.torque") + 0.01);
  const double t_show = 1.5;
  const double ts = live.change(model_of(q), t_show);
  EXPECT_GE(ts, t_show - 1e-9);
  // Nothing computed after the change with the old model is left.
  const std::vector<Sample> kept = live.all_samples();
  EXPECT_LE(kept.back().t, std::max(ts, t_show));
  EXPECT_LE(live.computed(), std::max(ts, t_show));
  ASSERT_TRUE(live.wait_for(3.0));
  // A synchronous session shown at 1.5 s and changed there.
  Session sync(p);
  sync.advance_to(t_show);
  EXPECT_EQ(sync.set("pto.torque", q.real("pto.torque")), Apply::Live);
  EXPECT_EQ(sync.changes().back().t, ts);
  sync.advance_to(3.0);
  expect_same(sync.samples(), live.all_samples(), 3.0);
  // ... and the change did change the run after ts.
  Session unchanged(p);
  unchanged.advance_to(3.0);
  const Sample a = interpolate_samples(unchanged.samples(), 3.0);
  const Sample b = interpolate_samples(live.all_samples(), 3.0);
  EXPECT_NE(a.energy_absorbed, b.energy_absorbed);
  EXPECT_EQ(live.generation(), 0);
}

TEST(LiveRun, RestartStartsAgainAtZero) {
  Scenario p = scenario();
  LiveRun live(model_of(p), kFps, 2.0);
  ASSERT_TRUE(live.wait_for(1.0));
  Scenario q = p;
  q.set("waves.frequency_hz", 0.75);
  live.restart(model_of(q));
  EXPECT_EQ(live.generation(), 1);
  ASSERT_TRUE(live.wait_for(1.5));
  Session fresh(q);
  fresh.advance_to(1.5);
  expect_same(fresh.samples(), live.all_samples(), 1.5);
  EXPECT_EQ(live.all_samples().front().t, 0.0);
}

TEST(LiveRun, RefusesBadSettings) {
  EXPECT_THROW(LiveRun(model_of(scenario()), 0, 1), InputError);
  EXPECT_THROW(LiveRun(model_of(scenario()), kFps, -1), InputError);
}

TEST(LiveSession, ShowsTheComputedRunAndScrubsBack) {
  Scenario p = scenario();
  Session s(p);
  s.run_on_worker(1.0);
  EXPECT_THROW(s.sim(), std::logic_error);
  EXPECT_EQ(s.time(), 0.0);
  s.advance_to(2.0);  // waits for the worker
  EXPECT_EQ(s.time(), 2.0);
  Session sync(p);
  sync.advance_to(2.0);
  expect_same(sync.samples(), s.samples(), 2.0);
  EXPECT_EQ(s.samples().back().t, 2.0);
  // Scrub back: the samples shown end at the shown frame.
  EXPECT_DOUBLE_EQ(s.show(0.51), 15 / kFps);
  EXPECT_LE(s.samples().back().t, s.time());
  EXPECT_EQ(s.sample_now().t, s.time());
  // Forward past what is computed: the display waits at the edge.
  const double shown = s.show(1e6);
  EXPECT_LE(shown, s.live()->computed());
  EXPECT_GE(shown, 2.0);
  // A live change at the shown frame; a reset-type change restarts at t = 0.
  s.show(1.0);
  EXPECT_EQ(s.set("pto.torque", 0.02), Apply::Live);
  EXPECT_GE(s.changes().back().t, 1.0 - 1e-9);
  EXPECT_LE(s.live()->computed(), std::max(1.0, s.changes().back().t));
  EXPECT_EQ(s.set("waves.frequency_hz", 0.8), Apply::Reset);
  EXPECT_EQ(s.time(), 0.0);
  EXPECT_TRUE(s.samples().empty() || s.samples().back().t == 0.0);
  EXPECT_EQ(s.live()->generation(), 1);
  // A refused value changes nothing.
  EXPECT_THROW(s.set("pto.torque", -1.0), InputError);
}
