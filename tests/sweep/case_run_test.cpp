// One case in its folder (engine/sweep/case_run): completion marker written last and checked
// against the scenario, failures recorded (as JSON that parses and round-trips, whatever the
// error says), the lock, and the records' travel (distribute).
#include "sweep/case_run.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/errors.hpp"
#include "common/files.hpp"
#include "common/json_check.hpp"
#include "core/error.hpp"
#include "sweep/distribute.hpp"

namespace fs = std::filesystem;
using namespace bs::sweep;

using bs::test::slurp;

namespace {

std::string tmpdir(const std::string& name) {
  return bs::test::fresh_tmpdir(name);
}

Sweep make(const std::string& out, const std::string& duration = "0.5") {
  return Sweep(
      SweepSpec::load_string(
          "base = \"../scenarios/default.toml\"\n[set]\n\"solver.duration\" = " + duration +
              "\n[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [0.8, -1.0]\n",
          std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/sweeps/test-inline.toml"),
      out);
}

}  // namespace

TEST(SweepCaseRun, MarkerFailureAndStaleness) {
  const std::string out = tmpdir("sweep-case-run");
  const Sweep sw = make(out);
  const Case& good = sw.cases()[0];
  const Case& bad = sw.cases()[1];
  EXPECT_EQ(read_case(sw, good).status, Status::pending);

  CaseRecord r = run_case(sw, good, bs::run::Format::both);
  ASSERT_EQ(r.status, Status::done) << r.error;
  const std::string dir = sw.case_dir(good);
  for (const char* f : {"timeseries.csv", "run.h5", "summary.json", "scenario.resolved.toml"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  EXPECT_EQ(r.summary, slurp(dir + "/summary.json"));
  EXPECT_EQ(slurp(dir + "/done.json"), "{\"case\": \"c0000\", \"scenario_digest\": \"" +
                                           digest(sw.scenario(good).to_toml(false)) + "\"}\n");
  const CaseRecord back = read_case(sw, good);
  EXPECT_EQ(back.status, Status::done);
  EXPECT_EQ(back.summary, r.summary);

  // A changed sweep (another duration) makes the finished case stale: pending, to be rerun.
  const Sweep changed = make(out, "0.6");
  const CaseRecord stale = read_case(changed, changed.cases()[0]);
  EXPECT_EQ(stale.status, Status::pending);
  EXPECT_NE(stale.error.find("stale"), std::string::npos);
  // Without the marker the files alone do not count.
  fs::remove(dir + "/done.json");
  EXPECT_EQ(read_case(sw, good).status, Status::pending);

  // The invalid case is recorded with the parameter's message and exit status 2.
  r = run_case(sw, bad, bs::run::Format::csv);
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.error.find("waves.frequency_hz = -1 is out of range"), std::string::npos) << r.error;
  const CaseRecord f = read_case(sw, bad);
  EXPECT_EQ(f.status, Status::failed);
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_EQ(f.error, r.error);
  EXPECT_FALSE(fs::exists(sw.case_dir(bad) + "/done.json"));

  // A failure record is replaced by a successful rerun.
  record_failure(sw, good, 4, "worker killed by signal 9");
  EXPECT_EQ(read_case(sw, good).status, Status::failed);
  EXPECT_EQ(run_case(sw, good, bs::run::Format::csv).status, Status::done);
  EXPECT_FALSE(fs::exists(dir + "/failed.json"));
  EXPECT_EQ(read_case(sw, good).status, Status::done);
}

TEST(SweepCaseRun, MarkersAreJsonWhateverTheErrorSays) {
  const std::string out = tmpdir("sweep-case-json");
  const Sweep sw = make(out);
  const Case& c = sw.cases()[0];
  const std::string error = "at t = 1 s: " + bs::test::kAwkwardText + " in /tmp/caf\xe9";
  record_failure(sw, c, 3, error);
  const auto failed = bs::test::expect_json_file(sw.case_dir(c) + "/failed.json");
  EXPECT_EQ(failed["case"], "c0000");
  EXPECT_EQ(failed["exit_code"], 3);
  // Read back: the error as written, the byte that is not UTF-8 as U+FFFD.
  const CaseRecord back = read_case(sw, c);
  EXPECT_EQ(back.status, Status::failed);
  EXPECT_EQ(back.exit_code, 3);
  EXPECT_EQ(back.error, "at t = 1 s: " + bs::test::kAwkwardText + " in /tmp/caf\xef\xbf\xbd");
  ASSERT_EQ(run_case(sw, c, bs::run::Format::csv).status, Status::done);
  EXPECT_EQ(bs::test::expect_json_files(sw.case_dir(c)), 2);  // done.json, summary.json
}

TEST(SweepCaseRun, LockedCaseIsNotRunTwice) {
  const std::string out = tmpdir("sweep-case-lock");
  const Sweep sw = make(out);
  fs::create_directories(out + "/.locks");
  const int fd = ::open((out + "/.locks/c0000").c_str(), O_CREAT | O_RDWR, 0644);
  ASSERT_GE(fd, 0);
  // flock locks belong to the open file description: a second open in this process conflicts.
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string e =
      bs::test::error_of([&] { run_case(sw, sw.cases()[0], bs::run::Format::csv); });
  EXPECT_NE(e.find("case c0000 is being run by another process"), std::string::npos) << e;
  ::close(fd);
  EXPECT_EQ(run_case(sw, sw.cases()[0], bs::run::Format::csv).status, Status::done);
}

TEST(SweepDistribute, SharesCoverEveryCaseOnce) {
  const Sweep sw =
      Sweep(SweepSpec::load_string("base = \"../scenarios/default.toml\"\n[[axis]]\nkey = "
                                   "\"pto.torque\"\nlinspace = [0.1, 0.2, 11]\n",
                                   std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/sweeps/t.toml"),
            "OUT");
  for (int parts : {1, 2, 3, 11}) {
    std::vector<int> seen(11, 0);
    for (int p = 0; p < parts; ++p)
      for (const Case* c : share(sw, p, parts)) {
        EXPECT_EQ(static_cast<int>(c->index) % parts, p);
        ++seen[c->index];
      }
    for (int s : seen) EXPECT_EQ(s, 1);
  }
}

TEST(SweepDistribute, PackUnpackAndExitStatus) {
  std::vector<CaseRecord> rs(3);
  rs[0] = {"c0000", Status::done, 0, "", "{\n  \"a\": 1\n}\n"};
  rs[1] = {"c0001", Status::failed, 3, "at t = 1 s: diverged; 12:34 \"quoted\"", ""};
  rs[2] = {"c0002", Status::pending, 0, "", ""};
  const auto back = unpack(pack(rs));
  ASSERT_EQ(back.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].id, rs[i].id);
    EXPECT_EQ(back[i].status, rs[i].status);
    EXPECT_EQ(back[i].exit_code, rs[i].exit_code);
    EXPECT_EQ(back[i].error, rs[i].error);
    EXPECT_EQ(back[i].summary, rs[i].summary);
  }
  EXPECT_THROW(unpack("5:c00"), std::runtime_error);
  // The sweep's exit status (core/error.hpp): the first failed case's, else 5 (kExitPending: cases
  // left, not bad input) while cases are pending, else 0.
  EXPECT_EQ(exit_status(rs), bs::kExitModel);
  EXPECT_EQ(exit_status({rs[0], rs[2]}), bs::kExitPending);
  EXPECT_EQ(exit_status({rs[0], rs[2]}), 5);
  EXPECT_EQ(exit_status({rs[0]}), bs::kExitOk);
  CaseRecord unknown = rs[1];
  unknown.exit_code = 0;  // a failure without a recorded code counts as internal
  EXPECT_EQ(exit_status({rs[2], unknown}), bs::kExitInternal);
}
