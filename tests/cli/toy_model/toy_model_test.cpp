// The toy hydro model (toy_model.cpp) runs through `simulate` in a program built from the app's
// commands and this folder: it is listed by --help, its parameters are declared and validated,
// and the released hull heaves at the damped natural frequency of m + A on the spring K, D.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/files.hpp"
#include "common/shell.hpp"

using bs::test::slurp;

namespace {

const std::string kExe = BUOYSCOPE_TOY_EXE;
const std::string kScen = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/";

}  // namespace

TEST(ToyModel, ListedAndItsParametersValidated) {
  auto r = bs::test::shell(kExe + " --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("linear heave spring of the tests"), std::string::npos) << r.out;
  r = bs::test::shell(kExe + " simulate " + kScen +
                      "case3-no-pendulum.toml --set hydro.model=toy --set "
                      "hydro.toy.stiffness=-1 --out /tmp/bs-toy-bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("hydro.toy.stiffness = -1 is out of range"), std::string::npos) << r.out;
}

TEST(ToyModel, SimulateHeavesAtTheDampedNaturalFrequency) {
  const std::string dir =
      (std::filesystem::path(BUOYSCOPE_BINARY_DIR) / "test-output" / "toy-model").string();
  const double K = 2000, D = 20, A = 10;
  auto r = bs::test::shell(kExe + " simulate " + kScen + "case3-no-pendulum.toml --out " + dir +
                           " --duration 10 --set hydro.model=toy --set waves.type=none" +
                           " --set hydro.toy.stiffness=2000 --set hydro.toy.damping=20" +
                           " --set hydro.toy.added_mass=10 --set initial.position=[0,0,-0.02]" +
                           " --set output.rate_hz=200");
  ASSERT_EQ(r.code, 0) << r.out;
  std::istringstream in(slurp(dir + "/timeseries.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<double> t, z;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) v.push_back(std::stod(cell));
    t.push_back(v[0]);
    z.push_back(v[3]);
  }
  std::vector<double> up;
  for (size_t i = 1; i < z.size(); ++i)
    if (z[i - 1] < 0 && z[i] >= 0)
      up.push_back(t[i - 1] + (t[i] - t[i - 1]) * -z[i - 1] / (z[i] - z[i - 1]));
  ASSERT_GE(up.size(), 5u);
  const double f = (up.size() - 1) / (up.back() - up.front());
  // The hull mass of the run (no pendulum in Case III), from its resolved scenario.
  const std::string resolved = slurp(dir + "/scenario.resolved.toml");
  const size_t hull = resolved.find("\n[hull]\n");
  ASSERT_NE(hull, std::string::npos);
  const size_t at = resolved.find("\nmass = ", hull);
  ASSERT_NE(at, std::string::npos);
  const double m = std::stod(resolved.substr(at + 8));
  const double wn = std::sqrt(K / (m + A)), zeta = D / (2 * std::sqrt(K * (m + A)));
  const double fd = wn * std::sqrt(1 - zeta * zeta) / (2 * M_PI);
  EXPECT_NEAR(f, fd, 1e-3 * fd) << "toy heave " << f << " Hz, analytic " << fd << " Hz";
}
