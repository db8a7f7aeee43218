// WeakScatterer bookkeeping: a disturbance far beyond a weak scatterer stops the model with a
// ModelError naming the time, the size, the place and the body tilt (instead of running on into a
// singular influence matrix), while a small disturbance is accepted.
#include <gtest/gtest.h>

#include <vector>

#include "bim/studies.hpp"
#include "bim/weak_scatterer.hpp"
#include "core/error.hpp"
#include "geometry/hull.hpp"

namespace bs::bim {
namespace {

TEST(WeakScatterer, BreakdownOfTheFreeSurfaceIsReported) {
  StudyConfig c;
  c.radius = 0.25;
  c.radial = 8;
  c.vertical = 4;
  c.nodes_per_wavelength = 6;
  c.inner_radius = 0.4;
  c.beach_width = 0.5;
  BimOptions o = make_options(c, 2 * kPi * 0.9);
  geom::PanelMesh hull = geom::hemisphere_panels(0.25, 0.1, c.radial, c.vertical, true);
  WeakScatterer bim(o, Waves(), &hull);
  BodyState b;
  b.t = 1.0;
  b.R = Eigen::AngleAxisd(0.5, Vec3::UnitY()).toRotationMatrix();
  std::vector<double> y(bim.state_size(), 0.0);
  bim.update_mask(b);
  EXPECT_NO_THROW(bim.accept(b, y.data()));
  // 0.6 m at one active node next to the body (the reach of this hull is 0.25 m).
  const int n = bim.grid().size();
  int k = 0;
  while (k < n && !bim.active(k)) ++k;
  ASSERT_LT(k, n);
  y[k] = 0.6;
  try {
    bim.accept(b, y.data());
    FAIL() << "no ModelError";
  } catch (const ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("t = 1.0"), std::string::npos) << m;
    EXPECT_NE(m.find("0.6"), std::string::npos) << m;
    EXPECT_NE(m.find("tilt 28.6"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace bs::bim
