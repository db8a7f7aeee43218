// The `hydrostatics` and `decay` commands end to end: JSON values against closed forms, and bad
// input (mesh, mode, model) answered with exit code 2 and a message naming the problem.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "common/files.hpp"
#include "common/shell.hpp"
#include "core/types.hpp"
#include "geometry/hull.hpp"
#include "geometry/mesh_io.hpp"

using namespace bs;
namespace fs = std::filesystem;

namespace {
using Result = bs::test::ShellResult;
Result run(const std::string& args) {
  return bs::test::shell(std::string(BUOYSCOPE_BINARY_DIR) + "/buoyscope " + args);
}
double number(const std::string& json, const std::string& key) {
  std::smatch m;
  std::regex re("\"" + key + "\": ([-+0-9.eE]+)");
  if (!std::regex_search(json, m, re)) return NAN;
  return std::stod(m[1]);
}
const std::string kCase3 =
    std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/case3-no-pendulum.toml";
}  // namespace

TEST(Commands, HydrostaticsOfCaseThree) {
  Result r = run("hydrostatics " + kCase3);
  ASSERT_EQ(r.code, 0) << r.out;
  const double a = 0.25, V = 2.0 / 3 * kPi * a * a * a;
  EXPECT_NEAR(number(r.out, "displaced_volume"), V, 1e-9);
  EXPECT_NEAR(number(r.out, "C33"), 1000 * 9.81 * kPi * a * a, 0.01 * 1926.2);
  EXPECT_NEAR(number(r.out, "C55"), 32.7249 * 9.81 * 0.05, 0.01 * 16.05);
  EXPECT_NEAR(number(r.out, "heave"), 0.0, 1e-3);
  EXPECT_NE(r.out.find("\"added_mass_inf\""), std::string::npos);
  // A pitched initial pose is evaluated as given.
  r = run("hydrostatics " + kCase3 + " --set initial.euler_deg=[0,5,0]");
  ASSERT_EQ(r.code, 0) << r.out;
}

TEST(Commands, HydrostaticsRejectsBadMesh) {
  fs::path d = fs::path(BUOYSCOPE_BINARY_DIR) / "test-output" / "hydro_cmd";
  fs::create_directories(d);
  geom::PanelMesh h = geom::hemisphere_panels(0.25, 0.1, 8, 4, true);
  h.faces.pop_back();
  geom::write_obj(h, (d / "open.obj").string());
  Result r = run("hydrostatics " + kCase3 + " --set hull.shape='\"mesh\"' --set hull.file='\"" +
                 (d / "open.obj").string() + "\"'");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("not closed"), std::string::npos) << r.out;
  r = run("hydrostatics " + kCase3 + " --set hull.shape='\"mesh\"' --set hull.file='\"" +
          (d / "nope.stl").string() + "\"'");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("cannot open"), std::string::npos) << r.out;
  r = run("hydrostatics " + kCase3 + " --set hull.radial_sections=2");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("hull.radial_sections"), std::string::npos) << r.out;
}

TEST(Commands, DecayArgumentsAndOutput) {
  Result r = run("decay " + kCase3 + " --mode heave --duration 6");
  ASSERT_EQ(r.code, 0) << r.out;
  const double f = number(r.out, "damped_frequency_hz");
  // The shipped model (cummins with the hull's database): measured 1.031 Hz; the
  // weak-scatterer's decay 1.024 Hz, froude-krylov's 0.99 (fk_model_test.cpp).
  EXPECT_NEAR(f, 1.03, 0.02);
  r = run("decay " + kCase3 + " --mode surge");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("heave, pitch, roll"), std::string::npos) << r.out;
  r = run("decay " + kCase3);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--mode"), std::string::npos) << r.out;
  r = run("decay " + kCase3 + " --mode pitch --set hydro.model='\"none\"'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("froude-krylov"), std::string::npos) << r.out;
}

// `bem` runs its frequencies as parts: -j 2 worker processes give the database of one process
// (OPENBLAS_NUM_THREADS=1 for both, so the same arithmetic); a part run by hand (--part K/M, a
// Slurm array task) is resumed by the run that writes the file, which computes only the rest;
// the parts folder goes once the file is written.
TEST(Commands, BemFrequenciesRunAsPartsAndResume) {
  const std::string d = bs::test::fresh_tmpdir("bem-parts");
  const std::string hull =
      std::string(BUOYSCOPE_SOURCE_DIR) + "/tests/data/bem-hemisphere-coarse.toml";
  const std::string args = "bem " + hull +
                           " --omega 2.5,3.5 --axisymmetric --periods 6 --steps-per-period 60 "
                           "--no-free-drift";
  const std::string one =
      "OPENBLAS_NUM_THREADS=1 " + std::string(BUOYSCOPE_BINARY_DIR) + "/buoyscope ";
  Result r = bs::test::shell(one + args + " --out " + d + "/serial.h5");
  ASSERT_EQ(r.code, 0) << r.out;
  r = run(args + " --out " + d + "/par.h5 -j 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(fs::exists(d + "/par.h5.parts"));
  const std::string serial = run("database " + d + "/serial.h5").out;
  auto without_source = [](std::string j) {
    j = std::regex_replace(j, std::regex("\"file\": \"[^\"]*\""), "");
    return std::regex_replace(j, std::regex("\"source\": \"[^\"]*\""), "");
  };
  EXPECT_EQ(without_source(run("database " + d + "/par.h5").out), without_source(serial));
  // A part by hand, then the run that writes the file: it computes only the other frequency.
  r = bs::test::shell(one + args + " --out " + d + "/hand.h5 --part 1/2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(d + "/hand.h5.parts/w-1.h5"));
  EXPECT_FALSE(fs::exists(d + "/hand.h5"));
  r = bs::test::shell(one + args + " --out " + d + "/hand.h5");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("resuming 1 of 2 frequencies"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("w 2.5 rad/s"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("w 3.5 rad/s"), std::string::npos) << r.out;
  EXPECT_EQ(without_source(run("database " + d + "/hand.h5").out), without_source(serial));
  EXPECT_EQ(run(args + " --out " + d + "/x.h5 --part 2/2").code, 2);
}
