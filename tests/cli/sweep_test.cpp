// `buoyscope sweep` end to end (the real binary): a 6-case froude-krylov sweep with -j 2 equals six
// `simulate --set` runs; the same sweep under mpirun is byte-identical per case; a SIGKILLed sweep
// resumes to the same table; an invalid value fails its case only; --dry-run, spec errors, the
// Slurm script run by hand with --task and --gather.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <thread>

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

std::string tmpdir(const std::string& name) {
  return bs::test::fresh_tmpdir(name);
}

void write(const std::string& p, const std::string& text) {
  std::ofstream(p) << text;
}

const std::string kScen = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/";

// A sweep of four 8 s cases of the default scenario (about a second each), written into d.
std::string four_case_sweep(const std::string& d) {
  const std::string spec = d + "/four.toml";
  write(spec, "base = \"" + kScen +
                  "default.toml\"\n[set]\n\"solver.duration\" = 8.0\n"
                  "[[axis]]\nkey = \"pto.torque\"\nvalues = [0.05, 0.1, 0.15, 0.2]\n");
  return spec;
}

// The 6-case sweep: 2 frequencies x 3 clutch torques, 2 s froude-krylov runs.
std::string six_case_spec(const std::string& dir, double duration = 2.0) {
  const std::string p = dir + "/six.toml";
  write(p, "base = \"" + kScen +
               "default.toml\"\n"
               "[set]\n\"solver.duration\" = " +
               std::to_string(duration) +
               "\n"
               "[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [0.8, 0.9]\n"
               "[[axis]]\nkey = \"pto.torque\"\nlinspace = [0.05, 0.17, 3]\n");
  return p;
}

// scenario.resolved.toml without its output.dir line (the only line that names the folder).
std::string without_output_dir(const std::string& toml) {
  std::istringstream in(toml);
  std::string line, out;
  bool in_output = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '[') in_output = line == "[output]";
    if (in_output && line.rfind("dir = ", 0) == 0) continue;
    out += line + "\n";
  }
  return out;
}

// Every regular file under `dir` (relative path -> contents), lock files left out.
std::map<std::string, std::string> tree(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_regular_file() && rel.rfind(".locks", 0) != 0) out[rel] = slurp(e.path().string());
  }
  return out;
}

bool have(const std::string& program) {
  return bs::test::shell("command -v " + program + " >/dev/null").code == 0;
}

}  // namespace

TEST(Sweep, SixCasesWithTwoWorkersEqualSimulateRuns) {
  const std::string d = tmpdir("sweep-six");
  const std::string spec = six_case_spec(d);
  Result r = run("sweep " + spec + " --out " + d + "/sw -j 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("6 cases, 0 already done, running 6 on 2 workers"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("sweep: 6 cases: 6 done, 0 failed, 0 pending"), std::string::npos) << r.out;
  const char* f[] = {"0.8", "0.9"};
  const char* T[] = {"0.05", "0.11", "0.17"};
  const std::string table = slurp(d + "/sw/sweep.csv");
  for (int k = 0; k < 6; ++k) {
    const std::string id = "c000" + std::to_string(k);
    const std::string ref = d + "/ref" + std::to_string(k);
    r = run("simulate " + kScen + "default.toml --set solver.duration=2 --set waves.frequency_hz=" +
            f[k / 3] + " --set pto.torque=" + T[k % 3] + " --out " + ref);
    ASSERT_EQ(r.code, 0) << r.out;
    const std::string c = d + "/sw/cases/" + id;
    EXPECT_EQ(slurp(c + "/timeseries.csv"), slurp(ref + "/timeseries.csv")) << id;
    EXPECT_EQ(slurp(c + "/summary.json"), slurp(ref + "/summary.json")) << id;
    EXPECT_EQ(without_output_dir(slurp(c + "/scenario.resolved.toml")),
              without_output_dir(slurp(ref + "/scenario.resolved.toml")))
        << id;
    EXPECT_TRUE(fs::exists(c + "/run.h5"));
    EXPECT_TRUE(fs::exists(c + "/done.json"));
    EXPECT_FALSE(fs::exists(c + "/worker.log"));
    // The table row: id, status, the two axis values, then the summary's numbers as written.
    const std::string row = id + ",done," + f[k / 3] + "," + T[k % 3] + ",cummins,";
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
    const std::string s = slurp(ref + "/summary.json");
    const size_t p = s.find("\"mean_power_w\": ") + 16;
    const std::string power = s.substr(p, s.find(',', p) - p);
    const std::string line =
        table.substr(table.find(row), table.find('\n', table.find(row)) - table.find(row));
    EXPECT_NE(line.find("," + power + ","), std::string::npos) << line << " / " << power;
  }
  EXPECT_EQ(table.rfind("case,status,waves.frequency_hz,pto.torque,hydro_model,duration_s,", 0),
            0u);
  EXPECT_TRUE(fs::exists(d + "/sw/sweep.h5"));
  // A rerun finds everything done and rewrites the same table.
  r = run("sweep " + spec + " --out " + d + "/sw -j 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("6 cases, 6 already done, running 0"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(d + "/sw/sweep.csv"), table);
}

TEST(Sweep, MpiRanksGiveTheLocalResultsByteForByte) {
  if (!BUOYSCOPE_HAVE_MPI) GTEST_SKIP() << "built without MPI (BUOYSCOPE_WITH_MPI)";
  ASSERT_TRUE(have("mpirun")) << "the build has MPI but mpirun is missing (openmpi-bin)";
  const std::string d = tmpdir("sweep-mpi");
  const std::string spec = six_case_spec(d);
  Result r = run("sweep " + spec + " --out " + d + "/sw -j 2");
  ASSERT_EQ(r.code, 0) << r.out;
  fs::rename(d + "/sw", d + "/local");
  // The same folder name, so that even output.dir in the resolved scenarios (and run.h5) match.
  r = bs::test::shell("cd " + d +
                      " && OMPI_MCA_btl_vader_single_copy_mechanism=none mpirun "
                      "--allow-run-as-root --oversubscribe -np 2 " +
                      BUOYSCOPE_EXE + " sweep " + spec + " --out " + d + "/sw");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("[rank 0/2] sweep"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[rank 1/2] sweep"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[rank 1/2] sweep " + spec + ": 3 cases"), std::string::npos) << r.out;
  const auto local = tree(d + "/local"), mpi = tree(d + "/sw");
  ASSERT_EQ(local.size(), mpi.size());
  size_t compared = 0;
  for (const auto& [path, bytes] : local) {
    ASSERT_TRUE(mpi.count(path)) << path;
    EXPECT_EQ(mpi.at(path), bytes) << path;
    ++compared;
  }
  // 7 files per case (timeseries.csv and .columns.csv, run.h5, summary.json, the resolved
  // scenario, run.manifest, done.json), sweep.csv, sweep.h5
  EXPECT_EQ(compared, 6u * 7u + 2u);
}

TEST(Sweep, KilledSweepResumesToTheSameTable) {
  const std::string d = tmpdir("sweep-kill");
  const std::string spec = four_case_sweep(d);
  Result r = run("sweep " + spec + " --out " + d + "/ref -j 2");
  ASSERT_EQ(r.code, 0) << r.out;

  // Start the same sweep, SIGKILL it once the first case is done (others mid-run).
  const std::string out = d + "/sw";
  std::vector<std::string> argv = {BUOYSCOPE_EXE, "sweep", spec, "--out", out, "-j", "2"};
  const pid_t pid = bs::test::spawn(argv, d + "/killed.log");
  ASSERT_GT(pid, 0);
  auto done_cases = [&] {
    std::set<std::string> s;
    for (const char* id : {"c0000", "c0001", "c0002", "c0003"})
      if (fs::exists(out + "/cases/" + id + "/done.json")) s.insert(id);
    return s;
  };
  const auto t0 = std::chrono::steady_clock::now();
  while (done_cases().empty() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int st = 0;
  ::waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto at_kill = done_cases();
  ASSERT_GE(at_kill.size(), 1u);
  ASSERT_LT(at_kill.size(), 4u) << "the sweep finished before it was killed";
  EXPECT_FALSE(fs::exists(out + "/sweep.csv"));
  // The workers died with the sweep: nothing more completes.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(done_cases(), at_kill);

  r = run("sweep " + spec + " --out " + out + " -j 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("4 cases, " + std::to_string(at_kill.size()) + " already done, running " +
                       std::to_string(4 - at_kill.size())),
            std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(out + "/sweep.csv"), slurp(d + "/ref/sweep.csv"));
  for (const char* id : {"c0000", "c0001", "c0002", "c0003"}) {
    EXPECT_EQ(slurp(out + "/cases/" + id + "/timeseries.csv"),
              slurp(d + "/ref/cases/" + id + "/timeseries.csv"))
        << id;
    EXPECT_FALSE(fs::exists(out + "/cases/" + id + "/timeseries.csv.tmp")) << id;
    EXPECT_FALSE(fs::exists(out + "/cases/" + id + "/run.h5.tmp")) << id;
  }
}

// Ctrl-C (SIGINT) once a case is done: the sweep stops its workers, writes the table with the
// finished cases done and the others pending, exits 130 and says how to resume; the same
// command then runs only the pending cases and gives the uninterrupted table.
TEST(Sweep, InterruptedSweepKeepsItsDoneCasesAndResumes) {
  const std::string d = tmpdir("sweep-int");
  const std::string spec = four_case_sweep(d);
  Result r = run("sweep " + spec + " --out " + d + "/ref -j 2");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string out = d + "/sw";
  const pid_t pid = bs::test::spawn({BUOYSCOPE_EXE, "sweep", spec, "--out", out, "-j", "1"},
                                    d + "/interrupted.log");
  ASSERT_GT(pid, 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(out + "/cases/c0000/done.json") &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  int st = 0;
  ::waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130);
  const std::string log = slurp(d + "/interrupted.log");
  EXPECT_NE(log.find("sweep: interrupted; run the same command again to resume"), std::string::npos)
      << log;
  const std::string table = slurp(out + "/sweep.csv");
  EXPECT_NE(table.find("c0000,done,0.05,"), std::string::npos) << table;
  EXPECT_NE(table.find("c0003,pending,0.2,"), std::string::npos) << table;
  for (const char* id : {"c0000", "c0001", "c0002", "c0003"}) {
    EXPECT_FALSE(fs::exists(out + "/cases/" + id + "/timeseries.csv.tmp")) << id;
    EXPECT_FALSE(fs::exists(out + "/cases/" + id + "/run.h5.tmp")) << id;
  }
  r = run("sweep " + spec + " --out " + out + " -j 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find("0 already done"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(out + "/sweep.csv"), slurp(d + "/ref/sweep.csv"));
}

TEST(Sweep, InvalidValueFailsItsCaseOnly) {
  const std::string d = tmpdir("sweep-invalid");
  const std::string spec = d + "/bad.toml";
  write(spec, "base = \"" + kScen +
                  "default.toml\"\n[set]\n\"solver.duration\" = 1.0\n"
                  "[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [0.8, -0.5, 0.9]\n");
  // Before the run: the invalid case is not counted as one to run.
  Result r = run("sweep " + spec + " --out " + d + "/sw --dry-run");
  EXPECT_NE(r.out.find("2 of 3 cases to run; 1 invalid"), std::string::npos) << r.out;
  r = run("sweep " + spec + " --out " + d + "/sw -j 2");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("c0001 FAILED (exit 2): " + spec +
                       ":4 [[axis]] waves.frequency_hz value 2: waves.frequency_hz = -0.5 is out "
                       "of range"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("3 cases: 2 done, 1 failed, 0 pending"), std::string::npos) << r.out;
  const std::string table = slurp(d + "/sw/sweep.csv");
  EXPECT_NE(table.find("c0000,done,0.8,"), std::string::npos) << table;
  EXPECT_NE(table.find("c0002,done,0.9,"), std::string::npos) << table;
  const size_t row = table.find("c0001,failed,-0.5,");
  ASSERT_NE(row, std::string::npos) << table;
  EXPECT_NE(table.find("is out of range", row), std::string::npos) << table;
  EXPECT_NE(slurp(d + "/sw/cases/c0001/failed.json").find("\"exit_code\": 2"), std::string::npos);
  EXPECT_FALSE(fs::exists(d + "/sw/cases/c0001/done.json"));
  // --dry-run shows the states and the reason.
  r = run("sweep " + spec + " --out " + d + "/sw --dry-run");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("c0000  done"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("c0001  invalid  -0.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 of 3 cases to run; 1 invalid"), std::string::npos) << r.out;
}

TEST(Sweep, DryRunWritesNothingAndSpecErrorsExit2) {
  const std::string d = tmpdir("sweep-dry");
  const std::string spec = six_case_spec(d);
  Result r = run("sweep " + spec + " --out " + d + "/sw --dry-run");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("case   status   waves.frequency_hz  pto.torque"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("c0005  pending  0.9                 0.17"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6 of 6 cases to run"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d + "/sw"));
  write(d + "/e.toml", "base = \"" + kScen +
                           "default.toml\"\n[[axis]]\nkey = \"pto.torq\"\n"
                           "values = [1]\n");
  r = run("sweep " + d + "/e.toml --out " + d + "/sw");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(d + "/e.toml:3: [[axis]] key: unknown parameter 'pto.torq' (did you mean "
                           "'pto.torque'?)"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(d + "/sw"));
  EXPECT_EQ(run("sweep " + spec + " --task 1").code, 2);  // needs --array-size
  EXPECT_NE(run("sweep " + spec + " --task 2 --array-size 2").out.find("allowed 0 to 1"),
            std::string::npos);
  EXPECT_NE(run("sweep " + spec + " --dry-run --gather").out.find("exclude each other"),
            std::string::npos);
  EXPECT_NE(run("sweep " + spec + " --time 1:00").out.find("go with --slurm"), std::string::npos);
  EXPECT_NE(run("sweep " + spec + " --format xml").out.find("allowed: csv, hdf5, both"),
            std::string::npos);
  EXPECT_NE(run("sweep " + spec + " --case c0009 --out " + d + "/sw")
                .out.find("cases c0000 to "
                          "c0005"),
            std::string::npos);
}

TEST(Sweep, SlurmScriptRunByHandThenGatherEqualsLocal) {
  const std::string d = tmpdir("sweep-slurm");
  const std::string spec = six_case_spec(d, 1.0);
  Result r = run("sweep " + spec + " --out " + d + "/local -j 2");
  ASSERT_EQ(r.code, 0) << r.out;
  r = bs::test::shell("cd " + d + " && " + BUOYSCOPE_EXE +
                      " sweep six.toml --out sw --slurm --array-size 2 --partition debug --time "
                      "10");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("jid=$(sbatch --parsable 'sw/slurm/sweep.sbatch') && sbatch "
                       "--dependency=afterany:${jid%%;*} 'sw/slurm/gather.sbatch'"),
            std::string::npos)
      << r.out;
  const std::string script = slurp(d + "/sw/slurm/sweep.sbatch");
  EXPECT_NE(script.find("#SBATCH --array=0-1\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --partition=debug\n#SBATCH --time=10\n"), std::string::npos);
  EXPECT_FALSE(fs::exists(d + "/sw/cases"));
  // Run the array's two tasks as Slurm would (from the folder it was prepared in), then gather.
  for (const char* task : {"1", "0"}) {
    r = bs::test::shell("cd " + d + " && SLURM_ARRAY_TASK_ID=" + task +
                        " bash sw/slurm/sweep.sbatch");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find(std::string("[task ") + task + "/2] sweep six.toml: 3 cases"),
              std::string::npos)
        << r.out;
  }
  EXPECT_FALSE(fs::exists(d + "/sw/sweep.csv"));  // tasks write no table
  r = bs::test::shell("cd " + d + " && bash sw/slurm/gather.sbatch");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(slurp(d + "/sw/sweep.csv"), slurp(d + "/local/sweep.csv"));
  for (int k = 0; k < 6; ++k) {
    const std::string c = "/cases/c000" + std::to_string(k);
    EXPECT_EQ(slurp(d + "/sw" + c + "/timeseries.csv"),
              slurp(d + "/local" + c + "/timeseries.csv"));
  }
  // --gather before the tasks ran reports the pending cases and fails: exit 5 (kExitPending; the
  // input is fine, the cases are not run yet).
  r = bs::test::shell("cd " + d + " && " + BUOYSCOPE_EXE + " sweep six.toml --out other --gather");
  EXPECT_EQ(r.code, 5) << r.out;
  EXPECT_NE(r.out.find("6 cases: 0 done, 0 failed, 6 pending"), std::string::npos) << r.out;
  EXPECT_NE(slurp(d + "/other/sweep.csv").find("c0003,pending,"), std::string::npos);
}

TEST(Sweep, ShippedSweepsAreValid) {
  const std::string d = tmpdir("sweep-shipped");
  const std::pair<const char*, int> shipped[] = {{"case3-frequency", 9},
                                                 {"case1-power-frequency", 99},
                                                 {"case1-angle-perturbations", 45},
                                                 {"clutch-torque-frequency", 30},
                                                 {"ch2-map", 273}};
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/sweeps"))
    n += e.path().extension() == ".toml";
  EXPECT_EQ(n, std::size(shipped)) << "a new shipped sweep: list it here";
  for (const auto& [name, cases] : shipped) {
    const Result r = run("sweep " + std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/sweeps/" + name +
                         ".toml --out " + d + "/" + name + " --dry-run");
    EXPECT_EQ(r.code, 0) << name << "\n" << r.out;
    const std::string c = std::to_string(cases);
    EXPECT_NE(r.out.find(c + " of " + c + " cases to run"), std::string::npos) << name << r.out;
    EXPECT_EQ(r.out.find("invalid"), std::string::npos) << name << r.out;
  }
  // Fig. 5.24: initial angles 1.0 to 2.0 rad in 0.1 rad steps at each frequency.
  const Result r = run("sweep " + std::string(BUOYSCOPE_SOURCE_DIR) +
                       "/assets/sweeps/case1-power-frequency.toml --out " + d + "/f --dry-run");
  for (const char* a : {"1\n", "1.1\n", "1.5\n", "1.9\n", "2\n"})
    EXPECT_NE(r.out.find(std::string("0.7                 ") + a), std::string::npos) << a << r.out;
}

TEST(Sweep, CrashedWorkerFailsItsCaseOnly) {
  const std::string d = tmpdir("sweep-crash");
  const std::string spec = d + "/three.toml";
  write(spec, "base = \"" + kScen +
                  "default.toml\"\n[set]\n\"solver.duration\" = 6.0\n"
                  "[[axis]]\nkey = \"pto.torque\"\nvalues = [0.05, 0.1, 0.15]\n");
  std::vector<std::string> argv = {BUOYSCOPE_EXE, "sweep", spec, "--out", d + "/sw", "-j", "1"};
  const pid_t pid = bs::test::spawn(argv, d + "/sweep.log");
  ASSERT_GT(pid, 0);
  // The first worker (case c0000) is the sweep's only child: kill it as a crash would.
  const pid_t worker = bs::test::first_child(pid, 30);
  ASSERT_GT(worker, 0);
  ASSERT_EQ(::kill(worker, SIGKILL), 0);
  int st = 0;
  ::waitpid(pid, &st, 0);
  const std::string log = slurp(d + "/sweep.log");
  ASSERT_TRUE(WIFEXITED(st)) << log;
  EXPECT_EQ(WEXITSTATUS(st), 4) << log;
  EXPECT_NE(log.find("c0000 FAILED (exit 4): worker killed by signal 9"), std::string::npos) << log;
  EXPECT_NE(log.find("3 cases: 2 done, 1 failed"), std::string::npos) << log;
  const std::string table = slurp(d + "/sw/sweep.csv");
  EXPECT_NE(table.find("c0000,failed,"), std::string::npos) << table;
  EXPECT_NE(table.find("c0001,done,"), std::string::npos) << table;
  EXPECT_NE(table.find("c0002,done,"), std::string::npos) << table;
  // A rerun runs the failed case again and completes the sweep.
  const Result r = run("sweep " + spec + " --out " + d + "/sw");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("3 cases, 2 already done, running 1"), std::string::npos) << r.out;
}

// --progress on sweep: plain prints a line per finished case, none only the failed ones; an
// unknown mode is an input error.
TEST(Sweep, ProgressModes) {
  const std::string d = tmpdir("sweep-progress");
  const std::string spec = d + "/p.toml";
  write(spec, "base = \"" + kScen +
                  "default.toml\"\n[set]\n\"solver.duration\" = 0.5\n"
                  "[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [0.8, 0.9]\n");
  Result r = run("sweep " + spec + " --out " + d + "/a --progress plain");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("c0001 done in "), std::string::npos) << r.out;
  r = run("sweep " + spec + " --out " + d + "/b --progress none");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out.find(" done in "), std::string::npos) << r.out;
  EXPECT_EQ(run("sweep " + spec + " --out " + d + "/c --progress loud").code, 2);
}
