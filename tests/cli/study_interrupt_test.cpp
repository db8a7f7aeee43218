// Ctrl-C during the study commands `hump`, `decay` and `ch2-map` keeps what they computed: each
// real run is sent SIGINT once its progress shows part of the work done; it exits 130 with a
// line saying how far it got, and its files hold exactly the finished units - the same bytes as
// an uninterrupted run that stops there (hump, decay), the finished grid points with the others
// nan, the finished bifurcation runs' samples (ch2-map).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/files.hpp"
#include "common/shell.hpp"

using bs::test::slurp;

namespace {

const std::string kAssets = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets";

struct Stopped {
  int code = -1;    // exit status, -1 when killed by the signal
  std::string err;  // stderr
};

// The words of s (no quoting: for arguments without spaces).
std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// Runs buoyscope with `args` (stdout to DIR/out.txt, stderr to DIR/err.txt), sends SIGINT once
// its stderr holds `when`, waits for it.
Stopped interrupt_when(const std::vector<std::string>& args, const std::string& when,
                       const std::string& dir) {
  std::vector<std::string> a = {BUOYSCOPE_EXE};
  a.insert(a.end(), args.begin(), args.end());
  const std::string log = dir + "/err.txt";
  const pid_t pid = bs::test::spawn(a, log, dir + "/out.txt");
  Stopped s;
  if (pid <= 0) return s;
  const auto t0 = std::chrono::steady_clock::now();
  while (slurp(log).find(when) == std::string::npos &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  s.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  s.err = slurp(log);
  return s;
}

// stdout of an uninterrupted run of `args` (split at spaces; its exit status must be 0).
std::string run_ok(const std::string& args, const std::string& dir) {
  const pid_t pid = bs::test::spawn(words(std::string(BUOYSCOPE_EXE) + " " + args),
                                    dir + "/ref_err.txt", dir + "/ref_out.txt");
  int st = 0;
  if (pid > 0) waitpid(pid, &st, 0);
  EXPECT_TRUE(pid > 0 && WIFEXITED(st) && WEXITSTATUS(st) == 0)
      << args << slurp(dir + "/ref_err.txt");
  return slurp(dir + "/ref_out.txt");
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

// hump: the steps done, as a run with the shorter --duration writes them.
TEST(StudyInterrupt, HumpKeepsTheStepsDone) {
  const std::string d = bs::test::fresh_tmpdir("interrupt-hump");
  const std::string opts = "--dt 0.005 --spacing 0.12 --probes 0,0.3";
  const Stopped s =
      interrupt_when(words("hump --duration 2 " + opts + " --progress plain --out " + d + "/h.csv"),
                     "hump:  20% (", d);
  ASSERT_EQ(s.code, 130) << s.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(s.err, m,
                                std::regex("hump: interrupted at t ([0-9.]+) s \\(([0-9]+) of 400 "
                                           "steps finished; wrote (.*) with their rows\\)\n")))
      << s.err;
  EXPECT_EQ(m[3].str(), d + "/h.csv");
  const int steps = std::stoi(m[2].str());
  EXPECT_GE(steps, 80);
  EXPECT_LT(steps, 400);
  const std::string part = slurp(d + "/h.csv");
  EXPECT_EQ(lines_of(part).size(), 1u + 2u * (steps + 1)) << s.err;  // header, 2 probes from t 0
  char duration[32];
  std::snprintf(duration, sizeof duration, "%.10g", steps * 0.005);
  run_ok("hump --duration " + std::string(duration) + " " + opts + " --progress none --out " + d +
             "/ref.csv",
         d);
  EXPECT_EQ(part, slurp(d + "/ref.csv"));
}

// decay: the samples up to the stop and their analysis, as a run of that duration gives them.
TEST(StudyInterrupt, DecayKeepsTheSamplesUpToTheStop) {
  const std::string d = bs::test::fresh_tmpdir("interrupt-decay");
  const std::string decay = "decay " + kAssets +
                            "/scenarios/case3-no-pendulum.toml --mode pitch "
                            "--set hydro.model=\"froude-krylov\" --progress ";
  const Stopped s = interrupt_when(words(decay + "plain --duration 200 --csv " + d + "/x.csv"),
                                   "decay:  20% (", d);
  ASSERT_EQ(s.code, 130) << s.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      s.err, m,
      std::regex("decay: interrupted at t ([0-9.]+) s \\(([0-9.]+) of 200 s finished; wrote (.*) "
                 "with the samples up to then; printed the analysis of them\\)\n")))
      << s.err;
  EXPECT_EQ(m[1].str(), m[2].str());
  EXPECT_EQ(m[3].str(), d + "/x.csv");
  const double t = std::stod(m[1].str());
  EXPECT_GE(t, 40.0);
  EXPECT_LT(t, 200.0);
  const std::string part = slurp(d + "/x.csv"), json = slurp(d + "/out.txt");
  // The header and a sample every 1 / 400 s from t = 0.
  EXPECT_EQ(lines_of(part).size(), 2u + static_cast<std::size_t>(t * 400 + 0.5)) << s.err;
  EXPECT_NE(json.find("\"zero_crossings\": "), std::string::npos) << json;
  const std::string ref_json =
      run_ok(decay + "none --duration " + m[1].str() + " --csv " + d + "/ref.csv", d);
  EXPECT_EQ(part, slurp(d + "/ref.csv"));
  EXPECT_EQ(json, ref_json);
}

namespace {

// "frequency_hz,initial_angle" of a bifurcation.csv row.
std::string run_key(const std::string& row) {
  return row.substr(0, row.find(',', row.find(',') + 1));
}

const std::string kMap =
    "--lags-deg 0:90:10 --freqs-hz 0.5:1.4:0.1 --periods 10 --bif-freqs-hz 0.8 --bif-angles 1 "
    "--bif-periods 3 --bif-transient 1";
const std::string kBif =
    "--lags-deg 45 --freqs-hz 1 --periods 1 --steps-per-period 500 --bif-freqs-hz 0.5:1.4:0.1 "
    "--bif-angles 0.5,1.5,2.5 --bif-periods 60 --bif-transient 40";

}  // namespace

// ch2-map during the map: the runs under way finish on both workers, the grid is written whole
// with nan where a point was not run, and no bifurcation.csv.
TEST(StudyInterrupt, Ch2MapKeepsTheFinishedPoints) {
  const std::string d = bs::test::fresh_tmpdir("interrupt-ch2-map");
  std::vector<std::string> args = words("ch2-map " + kMap + " --progress plain --out " + d + "/c");
  const Stopped s = interrupt_when(args, "ch2-map:  20% (power map points", d);
  ASSERT_EQ(s.code, 130) << s.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      s.err, m,
      std::regex("ch2-map: interrupted during the power map \\(([0-9]+) of 100 points finished; "
                 "wrote (.*)/power_map.csv with the other ([0-9]+) as nan; the bifurcation runs "
                 "not started, (.*)/bifurcation.csv not written\\)\n")))
      << s.err;
  const int done = std::stoi(m[1].str());
  EXPECT_EQ(done + std::stoi(m[3].str()), 100);
  EXPECT_EQ(m[2].str(), d + "/c");
  EXPECT_GE(done, 20);
  EXPECT_LT(done, 100);
  EXPECT_FALSE(std::filesystem::exists(d + "/c/bifurcation.csv"));
  const auto part = lines_of(slurp(d + "/c/power_map.csv"));
  run_ok("ch2-map " + kMap + " --progress none --out " + d + "/ref", d);
  const auto ref = lines_of(slurp(d + "/ref/power_map.csv"));
  ASSERT_EQ(part.size(), ref.size());
  ASSERT_EQ(ref.size(), 101u);
  EXPECT_EQ(part[0], ref[0]);
  int same = 0;
  for (std::size_t i = 1; i < ref.size(); ++i) {
    const std::string point = ref[i].substr(0, ref[i].rfind(',') + 1);  // lag,frequency,
    if (part[i] == ref[i])
      ++same;
    else
      EXPECT_EQ(part[i], point + "nan") << i;
  }
  EXPECT_EQ(same, done);
}

// ch2-map during the bifurcation runs: power_map.csv complete, bifurcation.csv the samples of the
// finished runs (each run whole, in the order of an uninterrupted run).
TEST(StudyInterrupt, Ch2MapKeepsTheFinishedBifurcationRuns) {
  const std::string d = bs::test::fresh_tmpdir("interrupt-ch2-bif");
  std::vector<std::string> args = words("ch2-map " + kBif + " --progress plain --out " + d + "/c");
  const Stopped s = interrupt_when(args, "ch2-map:  30% (bifurcation runs", d);
  ASSERT_EQ(s.code, 130) << s.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      s.err, m,
      std::regex("ch2-map: interrupted during the bifurcation runs \\(([0-9]+) of 30 runs "
                 "finished; wrote (.*)/bifurcation.csv with their samples; (.*)/power_map.csv "
                 "complete\\)\n")))
      << s.err;
  const std::size_t done = std::stoul(m[1].str());
  EXPECT_EQ(m[2].str(), d + "/c");
  EXPECT_GE(done, 8u);
  EXPECT_LT(done, 30u);
  run_ok("ch2-map " + kBif + " --progress none --out " + d + "/ref", d);
  EXPECT_EQ(slurp(d + "/c/power_map.csv"), slurp(d + "/ref/power_map.csv"));
  const auto part = lines_of(slurp(d + "/c/bifurcation.csv"));
  const auto ref = lines_of(slurp(d + "/ref/bifurcation.csv"));
  ASSERT_EQ(ref.size(), 1u + 30u * 20u);
  ASSERT_FALSE(part.empty());
  std::set<std::string> runs;
  for (std::size_t i = 1; i < part.size(); ++i) runs.insert(run_key(part[i]));
  EXPECT_EQ(runs.size(), done);
  std::vector<std::string> expected = {ref[0]};
  for (std::size_t i = 1; i < ref.size(); ++i)
    if (runs.count(run_key(ref[i]))) expected.push_back(ref[i]);
  EXPECT_EQ(part, expected);
}
