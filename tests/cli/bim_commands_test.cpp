// The `radiation` and `diffraction` commands: bad input exits 2 with a message naming the
// option; a tiny run writes the documented CSV columns with finite numbers.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace {

std::string exe() {
  return std::string(BUOYSCOPE_BINARY_DIR) + "/buoyscope";
}

int run(const std::string& args, std::string* err = nullptr) {
  const std::string log = std::string(BUOYSCOPE_BINARY_DIR) + "/bim_cli_err.txt";
  const int rc = std::system((exe() + " " + args + " 2> " + log + " > /dev/null").c_str());
  if (err) {
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    *err = s.str();
  }
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(BimCli, BadInputIsRejected) {
  std::string err;
  EXPECT_EQ(run("radiation --radius 1 --mode sway --ka 1 --out /tmp/x.csv", &err), 2);
  EXPECT_NE(err.find("--mode"), std::string::npos) << err;
  EXPECT_EQ(run("radiation --radius 1 --mode heave --ka 1,abc --out /tmp/x.csv", &err), 2);
  EXPECT_NE(err.find("--ka"), std::string::npos) << err;
  EXPECT_EQ(run("radiation --mode heave --ka 1 --out /tmp/x.csv", &err), 2);
  EXPECT_NE(err.find("--radius"), std::string::npos) << err;
  EXPECT_EQ(run("diffraction --radius 1 --out /tmp/x.csv", &err), 2);
  EXPECT_NE(err.find("--ka"), std::string::npos) << err;
  // A time step above the grid's stability limit is refused with the needed step count.
  EXPECT_EQ(run("radiation --radius 0.5 --mode heave --ka 1 --steps-per-period 20 --out /tmp/x.csv",
                &err),
            2);
  EXPECT_NE(err.find("--steps-per-period >="), std::string::npos) << err;
  EXPECT_EQ(run("diffraction --radius 1 --ka 0 --out /tmp/x.csv", &err), 2);
  EXPECT_NE(err.find("--ka"), std::string::npos) << err;
  EXPECT_EQ(
      run("diffraction --radius 1 --ka 1 --out /tmp/x.csv --set hydro.bim.desing_ld=-3", &err), 2);
  EXPECT_NE(err.find("hydro.bim.desing_ld"), std::string::npos) << err;
  // A first ring inside the waterline margin would be masked: refused, both keys named.
  EXPECT_EQ(run("radiation --radius 1 --mode heave --ka 1 --out /tmp/x.csv --set "
                "hydro.bim.first_ring=0.1 --set hydro.bim.waterplane_margin=0.2",
                &err),
            2);
  EXPECT_NE(err.find("hydro.bim.first_ring"), std::string::npos) << err;
  EXPECT_NE(err.find("hydro.bim.waterplane_margin"), std::string::npos) << err;
}

TEST(BimCli, TinyRadiationRunWritesCsv) {
  const std::string out = std::string(BUOYSCOPE_BINARY_DIR) + "/bim_cli_radiation.csv";
  std::remove(out.c_str());
  const std::string sets =
      " --set hydro.bim.nodes_per_wavelength=8 --set hydro.bim.beach_width=0.5"
      " --set hydro.bim.inner_radius=0.4 --set hull.radial_sections=8"
      " --set hull.vertical_sections=4";
  ASSERT_EQ(run("radiation --radius 0.5 --mode heave --ka 1 --periods 3 --fit-periods 1"
                " --steps-per-period 80 --out " +
                out + sets),
            0);
  std::ifstream in(out);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header.rfind("ka,added_mass,damping", 0), 0u) << header;
  double ka, a, b;
  char c;
  std::istringstream s(row);
  s >> ka >> c >> a >> c >> b;
  EXPECT_DOUBLE_EQ(ka, 1.0);
  EXPECT_GT(a, 0.2);
  EXPECT_LT(a, 1.0);
  EXPECT_GT(b, 0.0);
}

}  // namespace
