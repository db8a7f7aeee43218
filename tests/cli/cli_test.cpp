// End-to-end tests of the buoyscope CLI: every kind of bad input gives a clear message and a
// non-zero exit without touching earlier outputs; simulate writes its three files; the resolved
// scenario reproduces the run exactly.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/files.hpp"
#include "common/shell.hpp"

namespace fs = std::filesystem;

using bs::test::slurp;

namespace {

using Result = bs::test::ShellResult;  // out: stdout + stderr
Result run(const std::string& args) {
  return bs::test::shell(std::string(BUOYSCOPE_EXE) + " " + args);
}

std::string tmpdir(const std::string& name) {
  return bs::test::fresh_tmpdir(name);
}

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

const std::string kScen = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/";

}  // namespace

TEST(Cli, HelpForEveryCommand) {
  auto r = run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* c : {"simulate", "ch2-map"}) {
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
    auto h = run(std::string(c) + " --help");
    EXPECT_EQ(h.code, 0);
    EXPECT_NE(h.out.find("usage: buoyscope"), std::string::npos) << h.out;
  }
  EXPECT_NE(run("frobnicate").code, 0);
}

TEST(Cli, BadScenarioFilesGiveClearErrors) {
  const std::string d = tmpdir("bad");
  struct Case {
    std::string text, expect;
  } cases[] = {
      {"[waves]\nfrequncy_hz = 1.0\n", "did you mean 'waves.frequency_hz'"},
      {"[waves]\nfrequency_hz = 99.0\n", "allowed: [0.01, 20] Hz"},
      {"[waves]\namplitude = \"large\"\n", "waves.amplitude must be a number"},
      {"[pto]\ntype = \"magnetic\"\n", "\"hysteresis\", \"linear\", \"none\""},
      {"[hull]\ncg = [0, 0]\n", "hull.cg must be an array of numbers"},
      {"[waves\nfrequency_hz = 1\n", "TOML syntax error"},
      {"[hull]\nshape = \"mesh\"\n", "hull.file"},
      {"[hull]\ninertia = [[1,0,0],[0,-1,0],[0,0,1]]\n", "positive definite"},
      {"[solver]\nintegrator = \"euler\"\n", "\"ab4\", \"rk4\""},
  };
  int i = 0;
  for (const auto& c : cases) {
    std::string f = write(d, "bad" + std::to_string(i++) + ".toml", c.text);
    auto r = run("simulate " + f + " --out " + d + "/out --duration 0.1");
    EXPECT_EQ(r.code, 2) << c.text << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.text << "\n--> " << r.out;
    EXPECT_NE(r.out.find(f), std::string::npos) << "message must name the file: " << r.out;
    EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  }
  auto r = run("simulate " + d + "/missing.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("cannot open scenario file"), std::string::npos) << r.out;
}

TEST(Cli, BadSetValuesGiveClearErrors) {
  const std::string d = tmpdir("badset");
  struct Case {
    std::string set, expect;
  } cases[] = {
      {"waves.amplitude=-0.1", "out of range"},
      {"waves.amplitud=0.1", "did you mean 'waves.amplitude'"},
      {"waves.amplitude", "section.key=value"},
      {"waves.amplitude=abc", "not valid TOML"},
      {"pendulum.enabled=2", "true or false"},
      {"hydro.model='\"warp-drive\"'", "\"none\", \"prescribed\""},
  };
  for (const auto& c : cases) {
    auto r =
        run("simulate " + kScen + "default.toml --out " + d + " --duration 0.1 --set " + c.set);
    EXPECT_EQ(r.code, 2) << c.set << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.set << "\n--> " << r.out;
  }
  auto r = run("simulate " + kScen + "default.toml --duration -3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("out of range"), std::string::npos) << r.out;
  r = run("simulate " + kScen + "default.toml --bogus");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unexpected argument '--bogus'"), std::string::npos) << r.out;
}

TEST(Cli, SimulateWritesOutputsAndResolvedReproducesRun) {
  const std::string d1 = tmpdir("run1"), d2 = tmpdir("run2");
  auto r = run("simulate " + kScen + "default.toml --out " + d1 +
               " --duration 3 --set waves.amplitude=0.03 --set output.rate_hz=7");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"timeseries.csv", "summary.json", "scenario.resolved.toml"})
    EXPECT_TRUE(fs::exists(d1 + "/" + f)) << f;
  std::string ts = slurp(d1 + "/timeseries.csv");
  EXPECT_EQ(ts.substr(0, ts.find('\n')),
            "t,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,u,v,w,p,q,r,eta7,eta7_dot,pto_torque,pto_power,"
            "energy_absorbed,wave_elevation,work_external,work_hydro,work_damping");
  // Samples at exact multiples of 1/7 s: 0 .. 3 s -> 22 rows.
  std::istringstream in(ts);
  std::string line;
  std::getline(in, line);
  int rows = 0;
  double last_t = -1;
  while (std::getline(in, line)) {
    double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_NEAR(t, rows / 7.0, 1e-8);
    last_t = t;
    ++rows;
  }
  EXPECT_EQ(rows, 22);
  EXPECT_NEAR(last_t, 3.0, 1e-8);
  std::string summary = slurp(d1 + "/summary.json");
  for (const char* k :
       {"mean_power_w", "window", "energy_absorbed_j", "drift_speed_m_s", "pitch_amplitude_rad",
        "heave_amplitude_m", "encounter_frequency_hz", "stokes_drift_m_s",
        "wave_power_per_metre_w_m", "capture_width_ratio", "energy_balance", "pressure_work_j",
        "damping_dissipated_j", "mechanical_energy_change_j"})
    EXPECT_NE(summary.find(k), std::string::npos) << k;
  // The energy balance closes: dE = W_hydro + W_ext - E_pto up to the integration error.
  auto field = [&](const std::string& key) {
    const size_t p = summary.find("\"" + key + "\": ");
    return p == std::string::npos ? NAN : std::stod(summary.substr(p + key.size() + 4));
  };
  const double W = field("pressure_work_j"), err = field("balance_error_j");
  EXPECT_GT(std::abs(W), 1.0) << summary;
  EXPECT_LT(std::abs(err), 1e-3 * std::abs(W)) << summary;
  // Re-run from the resolved file alone (into another folder): identical time series.
  r = run("simulate " + d1 + "/scenario.resolved.toml --out " + d2);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(slurp(d2 + "/timeseries.csv"), ts);
}

TEST(Cli, FailedRunKeepsEarlierOutputs) {
  const std::string d = tmpdir("keep");
  auto r = run("simulate " + kScen + "default.toml --out " + d + " --duration 1");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string before = slurp(d + "/timeseries.csv");
  r = run("simulate " + kScen + "default.toml --out " + d + " --set waves.amplitude=-1");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(slurp(d + "/timeseries.csv"), before);
  EXPECT_FALSE(fs::exists(d + "/timeseries.csv.tmp"));
}
