// Free surface alone (no body): an initial Gaussian hump spreading in calm deep water, against
// the linear Cauchy-Poisson solution evaluated by quadrature (bim_util.hpp). Small grid.
#include <gtest/gtest.h>

#include <cstdio>

#include "bim/bim_util.hpp"
#include "bim/studies.hpp"

namespace bs::bim {
namespace {

struct HumpResult {
  double max_err = 0, peak = 0;
};

// bim::run_hump (the `hump` command's run) against the quadrature.
HumpResult run_hump(const GridSpec& gs, double s, double dt, double t_end,
                    const std::vector<double>& radii, bool print) {
  const double A = 0.01;
  const HumpSamples h = bim::run_hump(gs, A, s, dt, t_end, radii);
  HumpResult res;
  res.peak = A;
  for (size_t n = 0; n < h.t.size(); ++n) {
    for (size_t p = 0; p < h.radius.size(); ++p) {
      const double ref = test::cauchy_poisson(h.radius[p], h.t[n], A, s, 9.81);
      const double got = h.eta[p][n];
      res.max_err = std::max(res.max_err, std::abs(got - ref));
      if (print && n % 25 == 0)
        std::printf("t %.2f r %.3f bim %+.5f ref %+.5f\n", h.t[n], h.radius[p], got, ref);
    }
  }
  return res;
}

TEST(FreeSurface, GaussianHumpFollowsCauchyPoisson) {
  GridSpec gs;
  gs.spacing = 0.1;
  gs.inner_half = 1.5;
  gs.beach_width = 1.0;
  gs.stretch = 1.1;
  gs.damping_peak = 4.0;
  gs.ld = 2.0;  // the default hydro.bim.desing_ld
  gs.alpha = 1.0;
  gs.ref = 1.0;
  HumpResult r = run_hump(gs, 0.4, 0.02, 1.2, {0.0, 0.3, 0.6}, true);
  std::printf("max error %.3g of peak %.3g (%.2f %%)\n", r.max_err, r.peak,
              100 * r.max_err / r.peak);
  EXPECT_LT(r.max_err, 0.05 * r.peak);
}

// Desingularization law L_d = l_d h_ref (D_m / h_ref)^alpha: the hump error for a range of l_d
// at alpha = 1 and for the Cao et al. form alpha = 1/2 (h_ref = 1 m). Part of the evidence for
// the default (l_d = 2, alpha = 1; the radiation damping is the rest, docs/validation.md); every
// setting in the usual range must stay within the 5 % tolerance.
// (l_d = 0.5 was measured at 25 % of the peak: sources too close to the nodes; docs/validation.)
TEST(FreeSurface, DesingularizationStudy) {
  struct Case {
    double ld, alpha;
  };
  for (Case c : {Case{1.0, 1.0}, Case{2.0, 1.0}, Case{1.0, 0.5}}) {
    GridSpec gs;
    gs.spacing = 0.1;
    gs.inner_half = 1.5;
    gs.beach_width = 1.0;
    gs.stretch = 1.1;
    gs.damping_peak = 4.0;
    gs.ld = c.ld;
    gs.alpha = c.alpha;
    gs.ref = 1.0;
    HumpResult r = run_hump(gs, 0.4, 0.02, 1.2, {0.0, 0.3, 0.6}, false);
    std::printf("l_d %.2f alpha %.2f (L_d = %.3f m at D_m = 0.1 m): max error %.2f %% of peak\n",
                c.ld, c.alpha, c.ld * std::pow(0.1, c.alpha), 100 * r.max_err / r.peak);
    EXPECT_LT(r.max_err, 0.05 * r.peak);
  }
}

}  // namespace
}  // namespace bs::bim
