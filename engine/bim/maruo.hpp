// The far-field (Maruo) mean drift force from the linear wave field a forced run leaves on the
// free surface, the momentum-conservation form of WAMIT and BEMIO
// (docs/physics.md "Weak-scatterer BIM", far field):
//   the disturbance's first harmonic eta_s(r, th) (on e^{-i w t}) on the nodes of an annulus
//   r1 <= r <= r2 about the body is fitted by outgoing waves, eta_s = sum_m c_m H_m(k r) e^{i m th}
//   (m = -M..M, H_m the Hankel function of the first kind); its far field is
//   eta_s ~ A(th) e^{i k r} / sqrt(r), A(th) = sqrt(2 / (pi k)) e^{-i pi/4} sum_m c_m (-i)^m e^{i m
//   th}; the mean horizontal force (deep water) is the momentum the body takes from the incident
//   wave minus what its own waves carry away:
//     F = -(P_int / c) (cos b, sin b) - (rho g / 4) int |A|^2 (cos th, sin th) dth,
//     P_int = rho g c_g sqrt(2 pi / k) Re{a_I conj(A(b)) e^{-i pi/4}}
//   (c = w / k, c_g = c / 2; a_I the incident wave's complex amplitude at the centre, b its
//   direction; P_int the energy flux of the incident and disturbance waves' interference, which
//   for a body that absorbs nothing is minus the radiated power P_s = (rho g c_g / 2) int |A|^2).
// Only first-order quantities enter, so unlike a momentum-flux probe it needs no second-order
// field near the free surface.
#pragma once

#include <complex>
#include <vector>

#include "bim/weak_scatterer.hpp"
#include "core/types.hpp"

namespace bs::bim {

// Least-squares first harmonics of n signals sampled together: f_i(t) = c0 + a cos(w t) +
// b sin(w t), as fourier_fit, accumulated sample by sample.
class Harmonics {
 public:
  Harmonics(double omega, int n);
  void add(double t, const double* f);
  int size() const { return static_cast<int>(rhs_.size() / 3); }
  int samples() const { return samples_; }
  // a + i b of signal i: its complex amplitude on e^{-i w t}.
  std::complex<double> amplitude(int i) const;

 private:
  double omega_;
  Mat3 normal_ = Mat3::Zero();
  std::vector<double> rhs_;
  int samples_ = 0;
};

struct MaruoSpec {
  double k = 0, omega = 0, rho = 1000, g = 9.81;
  double r1 = 0, r2 = 0;  // the annulus of the fit, m, about `centre`
  Vec2 centre = Vec2::Zero();
  int max_order = 6;                    // M
  std::complex<double> incident = 0.0;  // a_I (0: calm water)
  double beta = 0;                      // the incident wave's direction, rad
};

struct MaruoDrift {
  Vec2 force = Vec2::Zero();      // N
  double radiated_power = 0;      // P_s, W
  double interference_power = 0;  // P_int, W
  double residual = 0;            // |fit - data| / |data| on the annulus
  int nodes = 0, rings = 0;       // nodes of the annulus, distinct radii among them
};

// xy: the nodes' horizontal positions; eta: their disturbance's first harmonic (same order).
// Throws std::invalid_argument when the annulus holds fewer than 2 * max_order + 2 nodes.
MaruoDrift maruo_drift(const std::vector<Vec2>& xy, const std::vector<std::complex<double>>& eta,
                       const MaruoSpec& s);

// Records a forced run's free-surface first harmonics over its fit window and gives its Maruo
// drift: the annulus from 2 R (R: the hull's waterline radius; at least R + 2 node spacings) to
// a node spacing inside the undamped inner region, the incident wave's amplitude from its
// elevation at the centre.
class MaruoRecorder {
 public:
  MaruoRecorder(const WeakScatterer& bim, double omega, const Vec2& centre, double hull_radius);
  // After a step to time t with state y (eta1 at the nodes first).
  void add(double t, const VecX& y);
  // Throws std::invalid_argument when the inner region leaves too few nodes beyond 2 R.
  MaruoDrift result() const;

 private:
  const WeakScatterer& bim_;
  double omega_;
  Vec2 centre_;
  double hull_radius_;
  Harmonics eta_, incident_;
};

}  // namespace bs::bim
