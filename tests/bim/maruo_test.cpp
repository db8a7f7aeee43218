// The far-field (Maruo) drift from a free-surface annulus (bim/maruo.hpp): its harmonic fit
// against fourier_fit, and its force and powers against the energy and momentum fluxes of a
// synthetic outgoing field integrated directly on a large circle.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "bim/forced.hpp"
#include "bim/maruo.hpp"

namespace bs::bim {
namespace {
using Cplx = std::complex<double>;

TEST(Harmonics, MatchesFourierFit) {
  const double w = 2.3;
  Harmonics h(w, 2);
  std::vector<double> t, f0, f1;
  for (int n = 0; n <= 300; ++n) {
    const double tn = 0.013 * n;
    const double v[2] = {
        0.4 + 1.5 * std::cos(w * tn) - 0.7 * std::sin(w * tn) + 0.1 * std::sin(3 * w * tn),
        -0.2 * std::sin(w * tn) + 0.05 * tn};
    h.add(tn, v);
    t.push_back(tn);
    f0.push_back(v[0]);
    f1.push_back(v[1]);
  }
  const Vec2 a0 = fourier_fit(t, f0, w), a1 = fourier_fit(t, f1, w);
  EXPECT_NEAR(h.amplitude(0).real(), a0(0), 1e-12);
  EXPECT_NEAR(h.amplitude(0).imag(), a0(1), 1e-12);
  EXPECT_NEAR(h.amplitude(1).real(), a1(0), 1e-12);
  EXPECT_NEAR(h.amplitude(1).imag(), a1(1), 1e-12);
}

// eta = sum_m c_m H_m(k r) e^{i m th} sampled on rings 2-4 m (with a decaying near field the fit
// must ignore), against the fluxes of the exact field on a circle of 400 m: the energy flux
// (rho g^2 / (4 w k)) Re{i eta conj(d eta / dr)} per unit length, and the momentum flux of a
// deep-water wave field in the far field, E / c along each direction. The incident wave's
// interference is checked through its energy flux, integrated directly (no stationary phase).
TEST(MaruoDrift, MatchesTheFluxesOfAnOutgoingField) {
  const double g = 9.81, rho = 1000, k = 1.3, w = std::sqrt(g * k);
  const std::vector<std::pair<int, Cplx>> modes = {
      {0, {0.010, 0.003}}, {1, {0.0, 0.004}}, {-1, {0.002, -0.001}}, {2, {0.0015, 0.0}}};
  auto hankel = [](int m, double x) {
    const int a = std::abs(m);
    const Cplx h(std::cyl_bessel_j(a, x), std::cyl_neumann(a, x));
    return m < 0 && (a % 2) ? -h : h;
  };
  auto field = [&](double r, double th) {
    Cplx s = 0;
    for (const auto& [m, c] : modes) s += c * hankel(m, k * r) * std::polar(1.0, m * th);
    return s;
  };
  std::vector<Vec2> xy;
  std::vector<Cplx> eta;
  for (double r = 2.0; r <= 4.0 + 1e-9; r += 0.25)
    for (int j = 0; j < 40; ++j) {
      const double th = 2 * kPi * j / 40;
      xy.emplace_back(r * std::cos(th), r * std::sin(th));
      eta.push_back(field(r, th) + 1e-4 * std::exp(-3 * r) * std::cos(th));
    }
  MaruoSpec s;
  s.k = k, s.omega = w, s.rho = rho, s.g = g, s.r1 = 2.0, s.r2 = 4.0, s.max_order = 5;
  s.incident = Cplx(0.02, 0.01), s.beta = 0.4;
  const MaruoDrift d = maruo_drift(xy, eta, s);
  // Direct fluxes on r = 400 m: the disturbance's own energy and momentum, and the
  // interference's energy with the incident wave a_I e^{i k r cos(th - b)}.
  const double R = 400, cg = 0.5 * w / k;
  const int n = 200000;
  double Ps = 0, Pint = 0, Mx = 0, My = 0;
  for (int j = 0; j < n; ++j) {
    const double th = 2 * kPi * j / n, dth = 2 * kPi / n, h = 1e-4;
    const Cplx es = field(R, th), es_r = (field(R + h, th) - field(R - h, th)) / (2 * h);
    const Cplx ei = s.incident * std::polar(1.0, k * R * std::cos(th - s.beta));
    const Cplx ei_r = Cplx(0, k * std::cos(th - s.beta)) * ei;
    const double f = rho * g * g / (4 * w * k);
    const double ps = f * std::real(Cplx(0, 1) * es * std::conj(es_r));
    Ps += ps * R * dth;
    Pint += f * std::real(Cplx(0, 1) * (ei * std::conj(es_r) + es * std::conj(ei_r))) * R * dth;
    Mx += ps / (w / k) * std::cos(th) * R * dth;
    My += ps / (w / k) * std::sin(th) * R * dth;
  }
  EXPECT_NEAR(d.radiated_power, Ps, 2e-3 * Ps);
  EXPECT_NEAR(d.interference_power, Pint, 2e-2 * std::abs(Pint) + 1e-3 * Ps);
  const double fx = -Pint / (w / k) * std::cos(s.beta) - Mx;
  const double fy = -Pint / (w / k) * std::sin(s.beta) - My;
  EXPECT_NEAR(d.force.x(), fx, 2e-2 * std::hypot(fx, fy));
  EXPECT_NEAR(d.force.y(), fy, 2e-2 * std::hypot(fx, fy));
  EXPECT_LT(d.residual, 1e-2);
  EXPECT_EQ(d.rings, 9);
  (void)cg;
}

TEST(MaruoDrift, TooFewNodesAreRefused) {
  std::vector<Vec2> xy = {{2, 0}, {0, 2}, {-2, 0}};
  std::vector<Cplx> eta(3, 0.01);
  MaruoSpec s;
  s.k = 1, s.omega = std::sqrt(9.81), s.r1 = 1.5, s.r2 = 3;
  EXPECT_THROW(maruo_drift(xy, eta, s), std::invalid_argument);
}

}  // namespace
}  // namespace bs::bim
