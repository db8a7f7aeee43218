// Tests of engine/physics/sea_state and the irregular Waves: the spectra integrate to Hs^2/16,
// the cos-2s spreading is normalized with the known mean cos, equal-frequency components share
// a spacing (the record repeats exactly after 1/df), equal-energy ones carry m0/N each, the seed
// decides the phases (same seed same sea, another seed another), a single-component sea is the
// regular wave bit for bit, the summed field satisfies the linear free-surface conditions, and
// the component file is read (and its errors name the line).
#include "physics/sea_state.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "../common/errors.hpp"
#include "core/error.hpp"
#include "physics/model.hpp"
#include "test_util.hpp"

using namespace bs;
using namespace bs::test;

namespace {

template <class F>
double integrate(F f, double a, double b, int n = 200000) {
  const double h = (b - a) / n;
  double s = 0;
  for (int i = 0; i < n; ++i) s += f(a + (i + 0.5) * h);
  return s * h;
}

Scenario sea(const std::string& type, int components = 64, std::int64_t seed = 1) {
  Scenario p;
  p.set("waves.type", type);
  p.set("waves.hs", 0.08);
  p.set("waves.tp", 1.2);
  p.set("waves.components", static_cast<std::int64_t>(components));
  p.set("waves.seed", seed);
  return p;
}

void expect_input_error(const std::function<void()>& f, const std::vector<std::string>& parts) {
  const std::string msg = error_of(f);
  ASSERT_FALSE(msg.empty()) << "no InputError";
  for (const auto& x : parts) EXPECT_NE(msg.find(x), std::string::npos) << msg << " lacks " << x;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::path(BUOYSCOPE_BINARY_DIR) / "test-output" / "sea_state";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(SeaState, SpectraIntegrateToSignificantHeight) {
  const double hs = 0.1, tp = 1.3;
  EXPECT_NEAR(integrate([&](double f) { return pierson_moskowitz(f, hs, tp); }, 1e-3, 40.0),
              hs * hs / 16, 1e-5 * hs * hs / 16);
  for (double gamma : {1.0, 3.3, 7.0}) {
    const Spectrum S("jonswap", hs, tp, gamma);
    EXPECT_NEAR(integrate(S, 1e-3, 40.0), hs * hs / 16, 1e-5 * hs * hs / 16) << gamma;
    // The peak is at 1/tp and higher than PM's by about gamma (before the scaling).
    EXPECT_GT(S(1 / tp), S(0.95 / tp));
    EXPECT_GT(S(1 / tp), S(1.05 / tp));
  }
  EXPECT_NEAR(Spectrum("jonswap", hs, tp, 1.0)(0.9), pierson_moskowitz(0.9, hs, tp), 1e-12);
  EXPECT_NEAR(jonswap_shape(1 / tp, hs, tp, 3.3) / pierson_moskowitz(1 / tp, hs, tp), 3.3, 1e-12);
}

TEST(SeaState, Cos2sSpreadingIsNormalizedWithKnownMeanCosine) {
  for (double s : {1.0, 4.0, 15.0}) {
    EXPECT_NEAR(integrate([&](double x) { return cos2s_density(x, s); }, -kPi, kPi, 20000), 1.0,
                1e-9);
    // E[cos theta] = s / (s + 1) for D ~ cos^2s(theta / 2).
    EXPECT_NEAR(integrate([&](double x) { return std::cos(x) * cos2s_density(x, s); }, -kPi, kPi,
                          20000),
                s / (s + 1), 1e-9);
    EXPECT_NEAR(cos2s_quantile(0.5, s), 0.0, 1e-9);
    EXPECT_NEAR(cos2s_quantile(0.2, s), -cos2s_quantile(0.8, s), 1e-6);
  }
  // The built sea: stratified directions reproduce the mean cosine.
  Scenario p = sea("jonswap", 200);
  p.set("waves.spreading", std::string("cos2s"));
  p.set("waves.spreading_s", 6.0);
  p.set("waves.direction_deg", 30.0);
  WaveSpec spec;
  build_sea_state(p, "test", spec);
  double mc = 0;
  for (const auto& c : spec.components) mc += std::cos(c.direction_rad - 30 * kDegToRad);
  EXPECT_NEAR(mc / 200, 6.0 / 7.0, 2e-3);
  EXPECT_NEAR(spec.direction_rad, 30 * kDegToRad, 1e-15);
}

TEST(SeaState, EqualFrequencyRepeatsExactlyAfterOneOverSpacing) {
  Scenario p = sea("jonswap", 40);
  WaveSpec spec;
  const SeaStateInfo info = build_sea_state(p, "test", spec);
  ASSERT_EQ(spec.components.size(), 40u);
  const double df = spec.components[1].frequency_hz - spec.components[0].frequency_hz;
  EXPECT_NEAR(info.repeat_period, 1 / df, 1e-9);
  const Spectrum S("jonswap", 0.08, 1.2, 3.3);
  for (const auto& c : spec.components) {
    EXPECT_NEAR(c.frequency_hz / df, std::round(c.frequency_hz / df), 1e-9);
    EXPECT_NEAR(c.amplitude, std::sqrt(2 * S(c.frequency_hz) * df), 1e-14);
  }
  // The band [0.5, 3] fp, snapped to the spacing.
  EXPECT_NEAR(spec.components.front().frequency_hz, 0.5 / 1.2 + 0.5 * df, 0.51 * df);
  EXPECT_NEAR(spec.components.back().frequency_hz, 3.0 / 1.2 - 0.5 * df, 0.51 * df);
  spec.ramp_periods = 0;
  const Waves w(spec);
  for (double t : {0.3, 7.1, 20.0})
    EXPECT_NEAR(w.elevation(0.4, -0.2, t + info.repeat_period), w.elevation(0.4, -0.2, t), 1e-9);
  EXPECT_GT(std::abs(w.elevation(0.4, -0.2, 3.0 + 0.5 * info.repeat_period) -
                     w.elevation(0.4, -0.2, 3.0)),
            1e-4);
}

TEST(SeaState, EqualEnergyComponentsCarryEqualShares) {
  Scenario p = sea("pierson-moskowitz", 50);
  p.set("waves.discretization", std::string("equal-energy"));
  p.set("waves.band", std::vector<double>{0.3, 8.0});
  WaveSpec spec;
  const SeaStateInfo info = build_sea_state(p, "test", spec);
  EXPECT_EQ(info.repeat_period, 0.0);
  double m0 = 0, bw = 0;
  for (const auto& c : spec.components) {
    EXPECT_NEAR(c.amplitude, spec.components[0].amplitude, 1e-15);
    m0 += 0.5 * c.amplitude * c.amplitude;
    bw += c.bandwidth_hz;
  }
  // Nearly all of PM's m0 lies in [0.3, 8] fp: the fraction above 8 fp is 1 - exp(-1.25 / 8^4).
  EXPECT_NEAR(m0, 0.08 * 0.08 / 16 * (1 - 1.25 / 4096), 1e-4 * m0);
  EXPECT_NEAR(bw, (8.0 - 0.3) / 1.2, 1e-9);
  for (size_t i = 1; i < spec.components.size(); ++i)
    EXPECT_GT(spec.components[i].frequency_hz, spec.components[i - 1].frequency_hz);
}

TEST(SeaState, SeedDecidesThePhases) {
  WaveSpec a, b, c;
  build_sea_state(sea("jonswap", 30, 5), "test", a);
  build_sea_state(sea("jonswap", 30, 5), "test", b);
  build_sea_state(sea("jonswap", 30, 6), "test", c);
  int same = 0, differ = 0;
  for (size_t i = 0; i < a.components.size(); ++i) {
    same += a.components[i].phase == b.components[i].phase;
    differ += a.components[i].phase != c.components[i].phase;
    EXPECT_GE(a.components[i].phase, 0.0);
    EXPECT_LT(a.components[i].phase, 2 * kPi);
    EXPECT_EQ(a.components[i].amplitude, c.components[i].amplitude);
  }
  EXPECT_EQ(same, 30);
  EXPECT_EQ(differ, 30);
  // The first phase of seed 5 is fixed by std::mt19937_64 (the same on every platform).
  std::mt19937_64 rng(5);
  EXPECT_EQ(a.components[0].phase, 2 * kPi * (static_cast<double>(rng() >> 11) * 0x1.0p-53));
}

TEST(SeaState, SingleComponentIsTheRegularWaveBitForBit) {
  const std::string file = temp_file(
      "one.csv", "# one component\nfrequency_hz,amplitude_m,phase_deg,direction_deg\n0.8,0.05,0,"
                 "22.918311805232928\n");
  for (double depth : {double(INFINITY), 2.5}) {
    Scenario p;
    p.set("environment.depth", depth);
    p.set("waves.frequency_hz", 0.8);
    p.set("waves.amplitude", 0.05);
    p.set("waves.direction_deg", 22.918311805232928);
    const Model reg = Model::build(p, "test");
    p.set("waves.type", std::string("spectrum-file"));
    p.set("waves.file", file);
    const Model irr = Model::build(p, "test");
    ASSERT_TRUE(irr.waves.irregular());
    ASSERT_EQ(irr.waves.components().size(), 1u);
    EXPECT_EQ(irr.waves.ramp_time(), reg.waves.ramp_time());
    EXPECT_EQ(irr.dt, reg.dt);
    for (double t : {0.5, 3.0, 9.7}) {
      const Vec3 x(0.3, -0.1, -0.12);
      const WavePoint a = reg.waves.at(x, t), b = irr.waves.at(x, t);
      EXPECT_EQ(a.phi, b.phi);
      EXPECT_EQ(a.phi_t, b.phi_t);
      EXPECT_EQ(a.phi_tt, b.phi_tt);
      EXPECT_EQ(a.vel, b.vel);
      EXPECT_EQ(a.vel_t, b.vel_t);
      EXPECT_EQ(a.hess, b.hess);
      EXPECT_EQ(reg.waves.elevation(x.x(), x.y(), t), irr.waves.elevation(x.x(), x.y(), t));
      EXPECT_EQ(reg.waves.surface(x.x(), x.y(), t).eta_t, irr.waves.surface(x.x(), x.y(), t).eta_t);
    }
  }
}

TEST(SeaState, SumSatisfiesLinearFreeSurfaceConditions) {
  Scenario p = sea("jonswap", 25);
  p.set("waves.spreading", std::string("cos2s"));
  p.set("environment.depth", 3.0);
  WaveSpec spec;
  spec.depth = 3.0;
  spec.ramp_periods = 0;
  build_sea_state(p, "test", spec);
  const Waves w(spec);
  ASSERT_EQ(w.components().size(), 25u);
  const double h = 1e-5;
  for (double t : {1.0, 4.2}) {
    const Vec3 x(0.2, 0.1, 0.0);
    const WavePoint a = w.at(x, t);
    const WaveSurface s = w.surface(x.x(), x.y(), t);
    EXPECT_NEAR(s.eta_t, a.vel.z(), 1e-12);
    EXPECT_NEAR(9.81 * s.eta, -a.phi_t, 1e-12);
    EXPECT_NEAR(a.hess.trace(), 0.0, 1e-10);
    EXPECT_NEAR(a.phi_t, (w.at(x, t + h).phi - w.at(x, t - h).phi) / (2 * h), 1e-7);
    EXPECT_NEAR(a.vel.x(), (w.at(x + Vec3(h, 0, 0), t).phi - w.at(x - Vec3(h, 0, 0), t).phi) / (2 * h),
                1e-7);
  }
  // Power and the spectral moments: deep-water J = rho g^2 / (4 pi) m_{-1} when depth -> inf.
  WaveSpec deep = spec;
  deep.depth = INFINITY;
  const Waves wd(deep);
  EXPECT_NEAR(wd.power_per_metre(1000), 1000 * 9.81 * 9.81 / (4 * kPi) * wd.moment(-1),
              1e-9 * wd.power_per_metre(1000));
  EXPECT_NEAR(4 * std::sqrt(wd.moment(0)), 2 * wd.amplitude(), 1e-15);
}

TEST(SeaState, ComponentFileIsReadAndErrorsNameTheLine) {
  const std::string ok = temp_file("ok.csv",
                                   "direction_deg, frequency_hz, amplitude_m, phase_deg\n"
                                   "# measured\n10, 0.5, 0.01, 90\n-10, 0.75, 0.02, 0\n");
  const auto c = read_component_file(ok);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].frequency_hz, 0.5);
  EXPECT_EQ(c[1].amplitude, 0.02);
  EXPECT_NEAR(c[0].phase, kPi / 2, 1e-15);
  EXPECT_NEAR(c[1].direction_rad, -10 * kDegToRad, 1e-15);
  Scenario p;
  p.set("waves.type", std::string("spectrum-file"));
  p.set("waves.file", ok);
  const Model m = Model::build(p, "test");
  EXPECT_NEAR(m.sea.repeat_period, 4.0, 1e-9);  // 0.5 and 0.75 Hz: multiples of 0.25 Hz
  EXPECT_NEAR(m.waves.omega(), 2 * kPi * 0.75, 1e-12);  // the larger spectral density
  const std::string bad = temp_file("bad.csv", "frequency_hz,amplitude_m,phase_deg,direction_deg\n"
                                               "0.5,0.01,0,0\n0.7,abc,0,0\n");
  expect_input_error([&] { read_component_file(bad); }, {"bad.csv:3", "amplitude_m", "abc"});
  const std::string hdr = temp_file("hdr.csv", "f,a\n0.5,0.1\n");
  expect_input_error([&] { read_component_file(hdr); }, {"hdr.csv:1", "phase_deg"});
  p.set("waves.file", std::string("no-such-file.csv"));
  expect_input_error([&] { Model::build(p, "test"); }, {"no-such-file.csv", "waves.file"});
  Scenario q = sea("jonswap");
  q.set("waves.band", std::vector<double>{2.0, 1.0});
  expect_input_error([&] { Model::build(q, "scen.toml"); }, {"scen.toml", "waves.band"});
}
