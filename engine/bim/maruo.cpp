// The far-field (Maruo) mean drift force from an annulus of the free surface; see maruo.hpp.
#include "bim/maruo.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace bs::bim {
namespace {
using Cplx = std::complex<double>;

// H_m^(1)(x) for any integer m (H_{-m} = (-1)^m H_m).
Cplx hankel1(int m, double x) {
  const int a = std::abs(m);
  const Cplx h(std::cyl_bessel_j(a, x), std::cyl_neumann(a, x));
  return m < 0 && (a % 2) ? -h : h;
}
}  // namespace

Harmonics::Harmonics(double omega, int n) : omega_(omega), rhs_(3 * static_cast<size_t>(n), 0.0) {}

void Harmonics::add(double t, const double* f) {
  const Vec3 b(1.0, std::cos(omega_ * t), std::sin(omega_ * t));
  normal_ += b * b.transpose();
  for (size_t i = 0; i < rhs_.size() / 3; ++i)
    for (int j = 0; j < 3; ++j) rhs_[3 * i + j] += b(j) * f[i];
  ++samples_;
}

std::complex<double> Harmonics::amplitude(int i) const {
  if (samples_ < 3) return 0.0;
  const Vec3 r(rhs_[3 * i], rhs_[3 * i + 1], rhs_[3 * i + 2]);
  const Vec3 x = normal_.ldlt().solve(r);
  return {x(1), x(2)};
}

MaruoDrift maruo_drift(const std::vector<Vec2>& xy, const std::vector<std::complex<double>>& eta,
                       const MaruoSpec& s) {
  std::vector<int> use;
  std::vector<double> radii;
  for (size_t i = 0; i < xy.size() && i < eta.size(); ++i) {
    const double r = (xy[i] - s.centre).norm();
    if (r < s.r1 || r > s.r2) continue;
    use.push_back(static_cast<int>(i));
    radii.push_back(r);
  }
  const int M = s.max_order, nm = 2 * M + 1;
  if (static_cast<int>(use.size()) < nm + 1)
    throw std::invalid_argument("Maruo far field: " + std::to_string(use.size()) +
                                " free-surface nodes between r = " + std::to_string(s.r1) +
                                " and " + std::to_string(s.r2) + " m, fewer than the " +
                                std::to_string(nm + 1) + " the fit needs");
  Eigen::MatrixXcd A(use.size(), nm);
  Eigen::VectorXcd b(use.size());
  for (size_t q = 0; q < use.size(); ++q) {
    const Vec2 d = xy[use[q]] - s.centre;
    const double r = d.norm(), th = std::atan2(d.y(), d.x());
    for (int m = -M; m <= M; ++m) A(q, m + M) = hankel1(m, s.k * r) * std::polar(1.0, m * th);
    b(q) = eta[use[q]];
  }
  const Eigen::VectorXcd c = A.colPivHouseholderQr().solve(b);
  MaruoDrift out;
  out.nodes = static_cast<int>(use.size());
  std::sort(radii.begin(), radii.end());
  out.rings = radii.empty() ? 0 : 1;
  for (size_t i = 1; i < radii.size(); ++i)
    if (radii[i] - radii[i - 1] > 1e-6 * (1 + radii[i])) ++out.rings;
  out.residual = b.norm() > 0 ? (A * c - b).norm() / b.norm() : 0.0;
  // d_m = c_m (-i)^m: A(th) = K sum_m d_m e^{i m th}.
  std::vector<Cplx> d(nm);
  for (int m = -M; m <= M; ++m) d[m + M] = c(m + M) * std::pow(Cplx(0, -1), m);
  const Cplx K = std::sqrt(2 / (kPi * s.k)) * std::polar(1.0, -kPi / 4);
  // Parseval: int |A|^2 = 2 pi |K|^2 sum |d_m|^2, int |A|^2 e^{i th} = 2 pi |K|^2 sum d_m
  // conj(d_{m+1}).
  double s0 = 0;
  Cplx s1 = 0;
  for (int j = 0; j < nm; ++j) {
    s0 += std::norm(d[j]);
    if (j + 1 < nm) s1 += d[j] * std::conj(d[j + 1]);
  }
  const double k2 = 2 * kPi * std::norm(K);
  const double i0 = k2 * s0;
  const Cplx i1 = k2 * s1;  // int |A|^2 (cos th + i sin th)
  Cplx Ab = 0;
  for (int j = 0; j < nm; ++j) Ab += d[j] * std::polar(1.0, (j - M) * s.beta);
  Ab *= K;
  const double c_ph = s.omega / s.k, cg = 0.5 * c_ph;
  out.radiated_power = 0.5 * s.rho * s.g * cg * i0;
  out.interference_power = s.rho * s.g * cg * std::sqrt(2 * kPi / s.k) *
                           std::real(s.incident * std::conj(Ab) * std::polar(1.0, -kPi / 4));
  const double push = -out.interference_power / c_ph;
  out.force = Vec2(push * std::cos(s.beta) - 0.25 * s.rho * s.g * i1.real(),
                   push * std::sin(s.beta) - 0.25 * s.rho * s.g * i1.imag());
  return out;
}

MaruoRecorder::MaruoRecorder(const WeakScatterer& bim, double omega, const Vec2& centre,
                             double hull_radius)
    : bim_(bim),
      omega_(omega),
      centre_(centre),
      hull_radius_(hull_radius),
      eta_(omega, bim.grid().size()),
      incident_(omega, 1) {}

void MaruoRecorder::add(double t, const VecX& y) {
  eta_.add(t, y.data());
  const double e0 =
      bim_.waves().enabled() ? bim_.waves().elevation(centre_.x(), centre_.y(), t) : 0;
  incident_.add(t, &e0);
}

MaruoDrift MaruoRecorder::result() const {
  const GridSpec& gs = bim_.options().grid;
  MaruoSpec s;
  s.omega = omega_;
  s.g = bim_.options().g;
  s.rho = bim_.options().rho;
  s.k = omega_ * omega_ / s.g;
  s.centre = centre_;
  s.r1 = std::max(2 * hull_radius_, hull_radius_ + 2 * gs.spacing);
  s.r2 = gs.inner_half - gs.spacing;
  if (bim_.waves().enabled()) {
    s.incident = incident_.amplitude(0);
    const Vec2 d = bim_.waves().direction();
    s.beta = std::atan2(d.y(), d.x());
  }
  std::vector<Vec2> xy;
  std::vector<std::complex<double>> eta;
  const auto& nodes = bim_.nodes();
  for (int i = 0; i < eta_.size() && i < static_cast<int>(nodes.size()); ++i) {
    if (!bim_.active(i)) continue;
    xy.push_back(nodes[i].head<2>());
    eta.push_back(eta_.amplitude(i));
  }
  return maruo_drift(xy, eta, s);
}

}  // namespace bs::bim
