// AB4/RK4 integration of the BIM free surface under prescribed motion; see forced.hpp.
#include "bim/forced.hpp"

#include <Eigen/QR>

namespace bs::bim {

ForcedRun::ForcedRun(WeakScatterer& bim, Motion motion, double dt)
    : bim_(bim), motion_(std::move(motion)), dt_(dt), y_(VecX::Zero(bim.state_size())) {
  bim_.update_mask(motion_(0.0).body);
}

VecX ForcedRun::f(double t, const VecX& y, BimLoads* loads, ForcedState* ms) {
  ForcedState m = motion_(t);
  VecX yd(y.size());
  bim_.evaluate(m.body, y.data(), yd.data(), loads);
  if (ms) *ms = m;
  return yd;
}

void ForcedRun::step() {
  const double h = dt_;
  VecX f0 = f(t_, y_, &loads_, &m_loads_);
  t_loads_ = t_;
  hist_.push_back(f0);
  if (hist_.size() > 4) hist_.erase(hist_.begin());
  if (hist_.size() < 4) {
    VecX k2 = f(t_ + 0.5 * h, y_ + 0.5 * h * f0, nullptr, nullptr);
    VecX k3 = f(t_ + 0.5 * h, y_ + 0.5 * h * k2, nullptr, nullptr);
    VecX k4 = f(t_ + h, y_ + h * k3, nullptr, nullptr);
    y_ += h / 6 * (f0 + 2 * k2 + 2 * k3 + k4);
  } else {
    y_ += h / 24 * (55 * hist_[3] - 59 * hist_[2] + 37 * hist_[1] - 9 * hist_[0]);
  }
  t_ += h;
  bim_.accept(motion_(t_).body, y_.data());
}

double window_mean(const std::vector<double>& t, const std::vector<double>& f) {
  double s = 0;
  for (size_t i = 0; i + 1 < f.size(); ++i) s += 0.5 * (f[i] + f[i + 1]) * (t[i + 1] - t[i]);
  return t.size() > 1 ? s / (t.back() - t.front()) : 0.0;
}

Vec2 fourier_fit(const std::vector<double>& t, const std::vector<double>& f, double omega) {
  const int n = static_cast<int>(t.size());
  MatX M(n, 3);
  VecX b(n);
  for (int i = 0; i < n; ++i) {
    M(i, 0) = 1;
    M(i, 1) = std::cos(omega * t[i]);
    M(i, 2) = std::sin(omega * t[i]);
    b(i) = f[i];
  }
  VecX c = M.colPivHouseholderQr().solve(b);
  return {c(1), c(2)};
}

double start_ramp(double t, double T, double* rd, double* rdd) {
  if (T <= 0 || t >= T) {
    if (rd) *rd = 0;
    if (rdd) *rdd = 0;
    return t >= 0 || T <= 0 ? 1.0 : 0.0;
  }
  if (t <= 0) {
    if (rd) *rd = 0;
    if (rdd) *rdd = 0;
    return 0.0;
  }
  const double s = t / T;
  if (rd) *rd = (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / T;
  if (rdd) *rdd = (60 * s - 180 * s * s + 120 * s * s * s) / (T * T);
  return 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
}

}  // namespace bs::bim
