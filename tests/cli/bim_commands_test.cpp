// The `radiation`, `diffraction`, `hump` and `beach` commands: bad input exits 2 with a message
// naming the option; a tiny run writes the documented CSV columns with finite numbers; the
// progress over several ka values (--progress plain | none).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/shell.hpp"

namespace {

std::string exe() {
  return std::string(BUOYSCOPE_BINARY_DIR) + "/buoyscope";
}

int run(const std::string& args, std::string* err = nullptr) {
  // One log per test: ctest runs these tests in parallel.
  const std::string log = std::string(BUOYSCOPE_BINARY_DIR) + "/bim_cli_err_" +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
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

TEST(BimCli, HumpAndBeachRejectBadInput) {
  std::string err;
  EXPECT_EQ(run("hump --duration 1", &err), 2);
  EXPECT_NE(err.find("--out"), std::string::npos) << err;
  EXPECT_EQ(run("hump --out /tmp/x.csv --probes 0,abc", &err), 2);
  EXPECT_NE(err.find("--probes"), std::string::npos) << err;
  EXPECT_EQ(run("hump --out /tmp/x.csv --dt 0", &err), 2);
  EXPECT_NE(err.find("--dt"), std::string::npos) << err;
  EXPECT_EQ(run("hump --out /tmp/x.csv --set hydro.bim.desing_ld=-3", &err), 2);
  EXPECT_NE(err.find("hydro.bim.desing_ld"), std::string::npos) << err;
  EXPECT_EQ(run("beach --radius 1 --out /tmp/x.csv", &err), 2);
  EXPECT_NE(err.find("--ka"), std::string::npos) << err;
  EXPECT_EQ(run("beach --radius 1 --ka 1 --amplitude -1 --out /tmp/x.csv", &err), 2);
  EXPECT_NE(err.find("--amplitude"), std::string::npos) << err;
}

// The hump at its centre starts at A exp(-r^2 / s^2) and falls (Cauchy-Poisson: eta(0, t)
// decreases at first); the tiny beach run has rings with a finite, non-zero wave on them.
TEST(BimCli, TinyHumpAndBeachRunsWriteCsv) {
  const std::string hump = std::string(BUOYSCOPE_BINARY_DIR) + "/bim_cli_hump.csv";
  std::remove(hump.c_str());
  ASSERT_EQ(run("hump --duration 0.2 --dt 0.02 --spacing 0.15 --probes 0 --out " + hump), 0);
  std::ifstream in(hump);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "probe,r,t,eta");
  int rows = 0;
  double first = 0, last = 0, r0 = 0;
  while (std::getline(in, line)) {
    double q, r, t, eta;
    char c;
    std::istringstream s(line);
    ASSERT_TRUE(s >> q >> c >> r >> c >> t >> c >> eta) << line;
    (rows == 0 ? first : last) = eta;
    r0 = r;
    ++rows;
  }
  EXPECT_EQ(rows, 11);
  EXPECT_LT(r0, 0.15);  // the node nearest to the centre
  EXPECT_NEAR(first, 0.01 * std::exp(-r0 * r0 / (0.4 * 0.4)), 1e-9);
  EXPECT_LT(last, first);
  EXPECT_GT(last, -first);

  const std::string beach = std::string(BUOYSCOPE_BINARY_DIR) + "/bim_cli_beach.csv";
  std::remove(beach.c_str());
  const std::string sets =
      " --set hydro.bim.nodes_per_wavelength=8 --set hydro.bim.beach_width=0.5"
      " --set hydro.bim.inner_radius=0.8 --set hull.radial_sections=8"
      " --set hull.vertical_sections=4";
  ASSERT_EQ(run("beach --radius 0.5 --ka 1 --periods 3 --fit-periods 1 --out " + beach + sets), 0);
  std::ifstream in2(beach);
  std::getline(in2, line);
  EXPECT_EQ(line.rfind("ka,omega,k,amplitude,r,re,im", 0), 0u) << line;
  rows = 0;
  while (std::getline(in2, line)) {
    double ka, w, k, a, r, re, im;
    char c;
    std::istringstream s(line);
    ASSERT_TRUE(s >> ka >> c >> w >> c >> k >> c >> a >> c >> r >> c >> re >> c >> im) << line;
    EXPECT_GE(r, 1.0);
    EXPECT_TRUE(std::isfinite(re) && std::isfinite(im));
    EXPECT_GT(std::hypot(re, im), 0.0);
    ++rows;
  }
  EXPECT_GE(rows, 1);
}

}  // namespace

namespace {

// The CSV without its wall_s column (the only one that differs between runs).
std::string without_wall_s(const std::string& path) {
  std::ifstream in(path);
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    for (size_t i = 0; i < cells.size(); ++i)
      if (i != 8) out += cells[i] + ",";  // wall_s is column 9
    out += "\n";
  }
  return out;
}

}  // namespace

// --progress plain: a line every 10 % of all the ka values, naming the one running, up to
// 100 %, the per-ka result lines as before; --progress none: no progress line, the same CSV.
TEST(BimCli, RadiationProgressPlainAndNone) {
  const std::string dir = std::string(BUOYSCOPE_BINARY_DIR);
  const std::string a = dir + "/bim_cli_progress_a.csv", b = dir + "/bim_cli_progress_b.csv";
  const std::string cmd =
      "radiation --radius 0.5 --mode heave --ka 1,1.5 --periods 3 --fit-periods 1"
      " --steps-per-period 80 --set hydro.bim.nodes_per_wavelength=8 --set "
      "hydro.bim.beach_width=0.5 --set hydro.bim.inner_radius=0.4 --set hull.radial_sections=8"
      " --set hull.vertical_sections=4 --out ";
  std::string err;
  ASSERT_EQ(run(cmd + a + " --progress plain", &err), 0) << err;
  for (int p = 10; p <= 100; p += 10) {
    const std::string head = "radiation: " + std::string(p < 100 ? " " : "") + std::to_string(p) +
                             "% (ka " + (p <= 50 ? "1, run 1" : "1.5, run 2") + " of 2, elapsed ";
    EXPECT_NE(err.find(head), std::string::npos) << head << "\n" << err;
  }
  EXPECT_LT(err.find("radiation: 100%"), err.find("radiation heave ka 1.5: added_mass")) << err;
  EXPECT_NE(err.find("radiation heave ka 1: added_mass"), std::string::npos) << err;
  EXPECT_EQ(err.find('\r'), std::string::npos);
  ASSERT_EQ(run(cmd + b + " --progress none", &err), 0) << err;
  EXPECT_EQ(err.find("% ("), std::string::npos) << err;
  EXPECT_NE(err.find("radiation heave ka 1.5: added_mass"), std::string::npos) << err;
  EXPECT_EQ(without_wall_s(a), without_wall_s(b));
  EXPECT_EQ(run(cmd + b + " --progress loud", &err), 2);
  EXPECT_NE(err.find("auto, bar, plain or none"), std::string::npos) << err;
}

// Ctrl-C during a study command keeps what it computed: the finished --ka values' rows are
// written, the running value is discarded, a line says how far it got, exit 130.
TEST(BimCli, InterruptedStudyKeepsTheFinishedValues) {
  const std::string out = std::string(BUOYSCOPE_BINARY_DIR) + "/bim_cli_interrupted.csv";
  const std::string log = std::string(BUOYSCOPE_BINARY_DIR) + "/bim_cli_interrupted.txt";
  std::remove(out.c_str());
  const std::vector<std::string> args = {exe(),
                                         "radiation",
                                         "--radius",
                                         "0.5",
                                         "--mode",
                                         "heave",
                                         "--ka",
                                         "1,1.5,2",
                                         "--periods",
                                         "3",
                                         "--fit-periods",
                                         "1",
                                         "--steps-per-period",
                                         "80",
                                         "--progress",
                                         "plain",
                                         "--out",
                                         out,
                                         "--set",
                                         "hydro.bim.nodes_per_wavelength=8",
                                         "--set",
                                         "hydro.bim.beach_width=0.5",
                                         "--set",
                                         "hydro.bim.inner_radius=0.4",
                                         "--set",
                                         "hull.radial_sections=8",
                                         "--set",
                                         "hull.vertical_sections=4"};
  const pid_t pid = bs::test::spawn(args, log);
  ASSERT_GT(pid, 0);
  auto text = [&] {
    std::ifstream in(log);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  // Stop it once the first value is done and the second has started.
  const auto t0 = std::chrono::steady_clock::now();
  while (text().find("ka 1.5, run 2 of 3") == std::string::npos &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  const std::string err = text();
  ASSERT_TRUE(WIFEXITED(st)) << err;
  EXPECT_EQ(WEXITSTATUS(st), 130) << err;
  EXPECT_NE(err.find("radiation: interrupted during ka 1.5 (1 of 3 values finished; wrote"),
            std::string::npos)
      << err;
  std::ifstream in(out);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 2u) << err;  // the header and ka 1
  EXPECT_EQ(lines[1].rfind("1,", 0), 0u) << lines[1];
}
