// The hydrodynamic database: checks, interpolation, RAO, impulse response; see database.hpp.
#include "hydrodb/database.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>

#include "core/error.hpp"

namespace bs::hydrodb {

void HydroDatabase::validate(const std::string& what) const {
  auto fail = [&](const std::string& m) { throw InputError(what + ": " + m); };
  if (omega.empty()) fail("no frequencies");
  for (size_t i = 0; i < omega.size(); ++i) {
    if (!(omega[i] > 0) || !std::isfinite(omega[i]))
      fail("frequency " + std::to_string(i) + " is " + std::to_string(omega[i]) +
           " rad/s (must be finite and > 0)");
    if (i > 0 && !(omega[i] > omega[i - 1])) fail("frequencies must be strictly ascending");
  }
  if (added_mass.size() != omega.size() || damping.size() != omega.size())
    fail("added mass / damping need one 6x6 matrix per frequency (" + std::to_string(omega.size()) +
         ")");
  if (excitation.size() != beta.size()) fail("excitation needs one row per wave direction");
  for (const auto& row : excitation)
    if (row.size() != omega.size()) fail("excitation needs one vector per frequency");
  if (!excitation_fk.empty() && excitation_fk.size() != beta.size())
    fail("the Froude-Krylov excitation needs one row per wave direction");
  for (const auto& row : excitation_fk)
    if (row.size() != omega.size())
      fail("the Froude-Krylov excitation needs one vector per frequency");
  for (size_t i = 0; i < omega.size(); ++i)
    if (!added_mass[i].allFinite() || !damping[i].allFinite())
      fail("non-finite added mass or damping at w = " + std::to_string(omega[i]) + " rad/s");
  if (!(rho > 0) || !(g > 0)) fail("rho and g must be > 0");
}

namespace {
// Index i and weight s of w between omega[i] and omega[i + 1] (clamped to the table).
template <class T, class F>
T interpolate(const std::vector<double>& om, double w, const T& lo_end, const T& hi_end, F at) {
  const int n = static_cast<int>(om.size());
  if (w <= om[0]) {
    const double s = std::max(0.0, w / om[0]);
    return (1 - s) * lo_end + s * at(0);
  }
  if (w >= om[n - 1]) {
    const double top = 2 * om[n - 1];
    const double s = std::min(1.0, (w - om[n - 1]) / (top - om[n - 1]));
    return (1 - s) * at(n - 1) + s * hi_end;
  }
  const int i = static_cast<int>(std::upper_bound(om.begin(), om.end(), w) - om.begin()) - 1;
  const double s = (w - om[i]) / (om[i + 1] - om[i]);
  return (1 - s) * at(i) + s * at(i + 1);
}
}  // namespace

Mat6 HydroDatabase::damping_at(double w) const {
  return interpolate<Mat6>(omega, w, Mat6::Zero(), Mat6::Zero(),
                           [&](int i) -> Mat6 { return damping[i]; });
}

Mat6 HydroDatabase::added_mass_at(double w) const {
  return interpolate<Mat6>(omega, w, added_mass[0], added_mass_inf,
                           [&](int i) -> Mat6 { return added_mass[i]; });
}

Vec6c HydroDatabase::excitation_at(double w, int ib) const {
  const auto& row = excitation.at(ib);
  return interpolate<Vec6c>(omega, w, row[0], Vec6c::Zero(),
                            [&](int i) -> Vec6c { return row[i]; });
}

Vec6c HydroDatabase::excitation_fk_at(double w, int ib) const {
  const auto& row = excitation_fk.at(ib);
  return interpolate<Vec6c>(omega, w, row[0], Vec6c::Zero(),
                            [&](int i) -> Vec6c { return row[i]; });
}

Vec6c HydroDatabase::rao(int iw, int ib, const Mat6& b_extra, const Mat6& c_extra) const {
  const double w = omega.at(iw);
  const Cplx I(0, 1);
  const Mat6c Z =
      (-w * w * (mass + added_mass[iw]) + c_extra + external_stiffness + stiffness).cast<Cplx>() +
      I * w * (damping[iw] + b_extra + external_damping).cast<Cplx>();
  return Z.fullPivLu().solve(excitation.at(ib).at(iw));
}

void impulse_response(HydroDatabase& db, double dt, double t_end) {
  const int n = db.nw();
  // Nodes of the piecewise-linear B(w): (0, 0), the table, one step past its end at 0.
  std::vector<double> w{0.0};
  std::vector<Mat6> B{Mat6::Zero()};
  for (int i = 0; i < n; ++i) {
    w.push_back(db.omega[i]);
    B.push_back(db.damping[i]);
  }
  const double step = n > 1 ? db.omega[n - 1] - db.omega[n - 2] : db.omega[0];
  w.push_back(db.omega[n - 1] + step);
  B.push_back(Mat6::Zero());
  const int nt = static_cast<int>(std::floor(t_end / dt + 1e-9)) + 1;
  db.irf_t.resize(nt);
  db.irf.assign(nt, Mat6::Zero());
  for (int k = 0; k < nt; ++k) {
    const double t = k * dt;
    db.irf_t[k] = t;
    Mat6 K = Mat6::Zero();
    for (size_t s = 0; s + 1 < w.size(); ++s) {
      const double a = w[s], b = w[s + 1];
      if (t == 0) {
        K += 0.5 * (B[s] + B[s + 1]) * (b - a);
        continue;
      }
      // int_a^b (B_a + m (w - a)) cos(w t) dw, m = (B_b - B_a) / (b - a).
      const Mat6 m = (B[s + 1] - B[s]) / (b - a);
      K += (B[s + 1] * std::sin(b * t) - B[s] * std::sin(a * t)) / t +
           m * ((std::cos(b * t) - std::cos(a * t)) / (t * t));
    }
    db.irf[k] = 2.0 / kPi * K;
  }
}

IrfCheck check_impulse_response(const HydroDatabase& db) {
  IrfCheck c;
  const int nt = static_cast<int>(db.irf_t.size());
  Vec6 scale = Vec6::Zero();
  for (const Mat6& B : db.damping) scale = scale.cwiseMax(B.diagonal().cwiseAbs());
  const double floor = 1e-6 * scale.maxCoeff();
  for (int i = 0; i < db.nw(); ++i) {
    const double w = db.omega[i];
    Mat6 Bk = Mat6::Zero();
    for (int k = 0; k + 1 < nt; ++k) {
      const double h = db.irf_t[k + 1] - db.irf_t[k];
      Bk += 0.5 * h *
            (db.irf[k] * std::cos(w * db.irf_t[k]) + db.irf[k + 1] * std::cos(w * db.irf_t[k + 1]));
    }
    c.damping.push_back(Bk);
    for (int r = 0; r < 6; ++r)
      for (int q = 0; q < 6; ++q) {
        if (!(scale(r) > floor) || !(scale(q) > floor)) continue;
        const double e = std::abs(Bk(r, q) - db.damping[i](r, q)) / std::sqrt(scale(r) * scale(q));
        if (e > c.max_relative_error) {
          c.max_relative_error = e;
          c.worst_mode = 6 * r + q;
          c.worst_omega = w;
        }
      }
  }
  return c;
}

namespace {
// The positive eigenvalue w^2 of C v = w^2 (M + A) v whose eigenvector is mostly mode j (by
// kinetic energy), or 0 when no such eigenpair has stiffness.
double coupled_omega2(const Mat6& C, const Mat6& MA, int j) {
  const Mat6 Cs = 0.5 * (C + C.transpose()), Ms = 0.5 * (MA + MA.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> es(Cs, Ms);
  if (es.info() != Eigen::Success) return 0;
  for (int e = 0; e < 6; ++e) {
    const double lam = es.eigenvalues()(e);
    if (!(lam > 1e-9 * Cs.cwiseAbs().maxCoeff() / Ms.cwiseAbs().maxCoeff())) continue;
    const Vec6 v = es.eigenvectors().col(e);
    int dominant = 0;
    double best = -1;
    for (int k = 0; k < 6; ++k) {
      const double energy = v(k) * v(k) * Ms(k, k);
      if (energy > best) best = energy, dominant = k;
    }
    if (dominant == j) return lam;
  }
  return 0;
}
}  // namespace

double natural_frequency(const HydroDatabase& db, int j) {
  if (!(db.stiffness(j, j) > 0)) return 0;
  double w = std::sqrt(coupled_omega2(db.stiffness, db.mass + db.added_mass_inf, j));
  if (!(w > 0)) return 0;
  for (int it = 0; it < 200; ++it) {
    const double next = std::sqrt(coupled_omega2(db.stiffness, db.mass + db.added_mass_at(w), j));
    if (!(next > 0)) return 0;
    if (std::abs(next - w) < 1e-12 * w) return next;
    w = 0.5 * (w + next);
  }
  return w;
}

}  // namespace bs::hydrodb
