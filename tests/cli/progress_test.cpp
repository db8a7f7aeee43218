// Progress and estimates of the commands that can run long: `hump`, `decay`, `ch2-map` and
// `database` print progress lines up to 100 % with --progress plain and none with --progress
// none (their outputs unchanged); every such command documents --progress; `simulate` of a long
// run prints its estimated wall time and output size first (then interrupted with SIGINT).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "common/files.hpp"
#include "common/shell.hpp"

namespace fs = std::filesystem;
extern char** environ;

using bs::test::slurp;

namespace {

using Result = bs::test::ShellResult;
Result run(const std::string& args) {
  return bs::test::shell(std::string(BUOYSCOPE_EXE) + " " + args);
}
bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}
const std::string kAssets = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets";

// stdout and stderr of a command, apart (D/out.txt, D/err.txt).
struct Split {
  int code;
  std::string out, err;
};
Split split(const std::string& args, const std::string& dir) {
  // shell() adds 2>&1 after the command: the redirections go inside a group.
  const Result r = bs::test::shell("{ " + std::string(BUOYSCOPE_EXE) + " " + args + " > " + dir +
                                   "/out.txt 2> " + dir + "/err.txt; }");
  return {r.code, slurp(dir + "/out.txt"), slurp(dir + "/err.txt")};
}

// Every decile line "LABEL:  10% (" ... "LABEL: 100% (" is there.
int deciles(const std::string& err, const std::string& label) {
  int n = 0;
  for (int p = 10; p <= 100; p += 10)
    n += has(err, label + ": " + std::string(p < 100 ? " " : "") + std::to_string(p) + "% (");
  return n;
}

}  // namespace

TEST(ProgressCli, EveryLongCommandDocumentsProgress) {
  for (const char* c : {"radiation", "diffraction", "beach", "hump", "decay", "ch2-map", "database",
                        "simulate", "render", "sweep"}) {
    const Result h = run(std::string(c) + " --help");
    if (h.code != 0 && std::string(c) == "render") continue;  // a build without the render layer
    EXPECT_EQ(h.code, 0) << c << h.out;
    EXPECT_TRUE(has(h.out, "--progress MODE")) << c << "\n" << h.out;
  }
}

TEST(ProgressCli, StudyCommandsPlainToOneHundredAndNone) {
  const std::string d = bs::test::fresh_tmpdir("progress-studies");
  // hump: the steps of the run.
  Split p =
      split("hump --duration 0.2 --dt 0.02 --spacing 0.15 --probes 0 --progress plain --out " + d +
                "/h1.csv",
            d);
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(deciles(p.err, "hump"), 10) << p.err;
  Split n = split("hump --duration 0.2 --dt 0.02 --spacing 0.15 --probes 0 --progress none --out " +
                      d + "/h2.csv",
                  d);
  ASSERT_EQ(n.code, 0) << n.err;
  EXPECT_FALSE(has(n.err, "% (")) << n.err;
  EXPECT_EQ(slurp(d + "/h1.csv"), slurp(d + "/h2.csv"));

  // decay: simulated seconds; the JSON on stdout is the same.
  const std::string decay = "decay " + kAssets +
                            "/scenarios/case3-no-pendulum.toml --mode pitch "
                            "--duration 4 --progress ";
  p = split(decay + "plain", d);
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(deciles(p.err, "decay"), 10) << p.err;
  EXPECT_TRUE(has(p.err, "decay: 100% (4 of 4 s, elapsed ")) << p.err;
  n = split(decay + "none", d);
  ASSERT_EQ(n.code, 0) << n.err;
  EXPECT_EQ(n.err, "");
  EXPECT_EQ(p.out, n.out);

  // ch2-map: the map points and the bifurcation runs on one progress.
  const std::string ch2 =
      "ch2-map --lags-deg 0:90:45 --freqs-hz 0.8:1.0:0.1 --bif-freqs-hz 0.8,1.0 --bif-angles 1 "
      "--bif-periods 20 --bif-transient 10 --steps-per-period 200 --out ";
  p = split(ch2 + d + "/c1 --progress plain", d);
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_GE(deciles(p.err, "ch2-map"), 7) << p.err;  // 11 runs: some deciles are jumped
  EXPECT_TRUE(has(p.err, "ch2-map: 100% (bifurcation runs 2 of 2 done, elapsed ")) << p.err;
  EXPECT_TRUE(has(p.err, "(power map points ")) << p.err;
  n = split(ch2 + d + "/c2 --progress none", d);
  ASSERT_EQ(n.code, 0) << n.err;
  EXPECT_FALSE(has(n.err, "% (")) << n.err;
  EXPECT_TRUE(has(n.err, "/c2/bifurcation.csv (20 samples)")) << n.err;
  for (const char* f : {"/power_map.csv", "/bifurcation.csv"})
    EXPECT_EQ(slurp(d + "/c1" + f), slurp(d + "/c2" + f)) << f;

  // database: by steps, the JSON unchanged.
  const std::string db = "database " + kAssets + "/databases/case3-hull.h5 --progress ";
  p = split(db + "plain", d);
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_TRUE(has(p.err, "database: 100% (")) << p.err;
  n = split(db + "none", d);
  ASSERT_EQ(n.code, 0) << n.err;
  EXPECT_EQ(n.err, "");
  EXPECT_EQ(p.out, n.out);
}

// A run of 10^6 s: the estimate comes first (measured on its first second), with the time-series
// rows x columns and the files' sizes; SIGINT then stops it (exit 130) long before the end.
TEST(ProgressCli, LongSimulationPrintsItsEstimateFirst) {
  const std::string d = bs::test::fresh_tmpdir("progress-long");
  std::vector<std::string> args = {BUOYSCOPE_EXE, "simulate",   kAssets + "/scenarios/default.toml",
                                   "--duration",  "1000000",    "--out",
                                   d + "/run",    "--progress", "plain"};
  const pid_t pid = bs::test::spawn(args, d + "/err.txt");
  ASSERT_GT(pid, 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (!has(slurp(d + "/err.txt"), "\n") &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  const std::string err = slurp(d + "/err.txt");
  ASSERT_TRUE(WIFEXITED(st)) << err;
  EXPECT_EQ(WEXITSTATUS(st), 130) << err;
  // The first line: the estimate (the default scenario: 20 samples a second, every column).
  const std::string first = err.substr(0, err.find('\n'));
  EXPECT_TRUE(std::regex_search(
      first, std::regex("^simulate: estimated [0-9].* wall time \\(from the first [0-9.]+ s\\) "
                        "for 1000000 s simulated; outputs: timeseries 20000001 rows x [0-9]+ "
                        "columns \\(timeseries.csv about [0-9.]+ GB at [0-9]+ bytes a row, run.h5 "
                        "holding [0-9.]+ GB of values before compression\\)$")))
      << first;
  EXPECT_TRUE(has(err, "interrupted at t = ")) << err;
}
