// The exit-code policy (core/error.hpp kExitCodes): the table that `buoyscope --help` prints and
// README.md "Exit codes" repeats are the same, and one real case drives each code.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <set>
#include <thread>

#include "common/files.hpp"
#include "common/shell.hpp"
#include "core/error.hpp"

namespace {

using bs::test::slurp;

bs::test::ShellResult run(const std::string& args) {
  return bs::test::shell(std::string(BUOYSCOPE_EXE) + " " + args);
}

const std::string kDefault = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml";

// The exit status of a spawned command (-1 when it did not exit normally).
int wait_code(pid_t pid) {
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

}  // namespace

TEST(ExitCodes, OneTableInHelpAndReadme) {
  const std::string help = run("--help").out;
  const std::string readme = slurp(std::string(BUOYSCOPE_SOURCE_DIR) + "/README.md");
  const size_t section = readme.find("### Exit codes");
  ASSERT_NE(section, std::string::npos);
  const std::string table =
      readme.substr(section, readme.find("\n\n", readme.find("| code", section)) - section);
  std::set<int> codes;
  for (const auto& e : bs::kExitCodes) {
    EXPECT_TRUE(codes.insert(e.code).second) << "code " << e.code << " twice";
    const std::string row = "| " + std::to_string(e.code) + " | " + e.meaning + " |";
    EXPECT_NE(table.find(row), std::string::npos) << "README.md lacks the row\n" << row;
    char head[16];
    std::snprintf(head, sizeof head, "\n  %-4d ", e.code);
    EXPECT_NE(help.find(head), std::string::npos) << "--help lacks code " << e.code;
  }
  // No README row for a code the program does not have.
  size_t rows = 0;
  for (size_t p = table.find("\n| "); p != std::string::npos; p = table.find("\n| ", p + 1))
    rows += std::isdigit(static_cast<unsigned char>(table[p + 3])) != 0;
  EXPECT_EQ(rows, std::size(bs::kExitCodes)) << table;
}

TEST(ExitCodes, OneCaseOfEachCode) {
  const std::string d = bs::test::fresh_tmpdir("exit-codes");
  EXPECT_EQ(run("simulate " + kDefault + " --duration 0.5 --out " + d + "/ok").code, bs::kExitOk);
  std::ofstream(d + "/raise.py") << "raise RuntimeError('a script of its own failing')\n";
  EXPECT_EQ(run("script " + d + "/raise.py").code, bs::kExitFailure);
  EXPECT_EQ(run("simulate " + d + "/no-such.toml").code, bs::kExitInput);
  // A 0.5 s step against the buoy's ~1 s natural periods diverges (tests/cli/fault_test.cpp).
  EXPECT_EQ(run("simulate " + kDefault + " --out " + d + "/nan --duration 30 --set solver.dt=0.5" +
                " --set waves.frequency_hz=0.5 --set hydro.cummins.drift=none")
                .code,
            bs::kExitModel);
  // A sweep worker killed as a crash would.
  std::ofstream(d + "/two.toml") << "base = \"" << kDefault
                                 << "\"\n[set]\n\"solver.duration\" = 6.0\n"
                                    "[[axis]]\nkey = \"pto.torque\"\nvalues = [0.05, 0.1]\n";
  pid_t pid =
      bs::test::spawn({BUOYSCOPE_EXE, "sweep", d + "/two.toml", "--out", d + "/crash", "-j", "1"},
                      d + "/crash.log");
  ASSERT_GT(pid, 0);
  const pid_t worker = bs::test::first_child(pid, 30);
  ASSERT_GT(worker, 0);
  ::kill(worker, SIGKILL);
  EXPECT_EQ(wait_code(pid), bs::kExitInternal) << slurp(d + "/crash.log");
  // Slurm's job array written, its tasks not run: gathering finds every case pending.
  ASSERT_EQ(run("sweep " + d + "/two.toml --out " + d + "/slurm --slurm").code, bs::kExitOk);
  EXPECT_EQ(run("sweep " + d + "/two.toml --out " + d + "/slurm --gather").code, bs::kExitPending);
  // Ctrl-C during a long run.
  pid = bs::test::spawn(
      {BUOYSCOPE_EXE, "simulate", kDefault, "--duration", "100000", "--out", d + "/int"},
      d + "/int.log");
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ::kill(pid, SIGINT);
  EXPECT_EQ(wait_code(pid), bs::kExitInterrupted) << slurp(d + "/int.log");
}
