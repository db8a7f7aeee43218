// Faults, end to end on the real binary (docs/validation.md "Reliability"): a full disk and an
// unwritable output folder during simulate, render, script and sweep (exit 2 naming the path and
// the cause, earlier outputs intact, no partial file under a final name but the fragmented MP4,
// which stays decodable); a rerun leaves no stale file of the earlier run; SIGKILL at random points
// of `simulate --record` and `render` leaves only complete files (each byte-identical to the
// uninterrupted run's or to the earlier run's) and a rerun recovers; a flipped bit in a recorded
// run is reported; a non-finite state stops the run with a ModelError and keeps its outputs up to
// then, marked partial; a recorded run refuses physics keys.
//
// The full disk is a small tmpfs mounted by the test (root); where mounting is not permitted the
// commands run with RLIMIT_FSIZE instead (writes fail with EFBIG, "File too large"). The
// unwritable folder is a read-only tmpfs, or a folder without write permission for a non-root
// user; a root user who cannot mount skips that case and says so.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include "capture/png_io.hpp"
#include "common/errors.hpp"
#include "common/files.hpp"
#include "common/shell.hpp"
#include "core/run_files.hpp"

namespace fs = std::filesystem;
extern char** environ;

using bs::test::slurp;

namespace {

const std::string kExe = BUOYSCOPE_EXE;
const std::string kDefault = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml";

std::string tmpdir(const std::string& name) {
  fs::path d = fs::path(BUOYSCOPE_BINARY_DIR) / "test-tmp" / ("fault-" + name);
  umount2(d.c_str(), MNT_DETACH);  // a mount left by an earlier, aborted run
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

// Every regular file of a folder with its bytes.
std::map<std::string, std::string> files_of(const std::string& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) m[e.path().filename().string()] = slurp(e.path().string());
  return m;
}

// "" when DIR's manifest NAME exists and every file matches it, else the problem.
std::string manifest_problem(const std::string& dir, const std::string& name) {
  try {
    const auto m = bs::read_manifest(dir, name);
    if (!m) return "no " + name;
    bs::verify_manifest(dir, *m);
    return "";
  } catch (const bs::InputError& e) {
    return e.what();
  }
}

bool has_temporaries(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".tmp") return true;
  return false;
}

// A folder whose file system is nearly full: a tmpfs of `bytes` when the test may mount one,
// else a plain folder whose commands run under RLIMIT_FSIZE = `bytes` (EFBIG instead of ENOSPC).
class SmallDisk {
 public:
  SmallDisk(const std::string& name, long bytes, bool read_only = false) : dir_(tmpdir(name)) {
    const std::string opts = "size=" + std::to_string(bytes) + ",mode=0777";
    mounted_ = mount("tmpfs", dir_.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, opts.c_str()) == 0;
    if (!mounted_) limit_kb_ = bytes / 1024;
    std::printf("[ fault    ] %s: %s\n", name.c_str(),
                mounted_ ? ("tmpfs of " + std::to_string(bytes) + " bytes").c_str()
                         : "mount not permitted: RLIMIT_FSIZE");
  }
  ~SmallDisk() {
    if (mounted_) umount2(dir_.c_str(), MNT_DETACH);
  }
  const std::string& dir() const { return dir_; }
  bool mounted() const { return mounted_; }
  // The error a write into the folder gets.
  std::string cause() const { return mounted_ ? "No space left on device" : "File too large"; }
  // A command line run with this folder's limit.
  bs::test::ShellResult run(const std::string& args) const {
    std::string cmd = kExe + " " + args;
    if (!mounted_)
      cmd =
          "bash -c \"trap '' XFSZ; ulimit -f " + std::to_string(limit_kb_) + "; exec " + cmd + "\"";
    return bs::test::shell(cmd);
  }

 private:
  std::string dir_;
  bool mounted_ = false;
  long limit_kb_ = 0;
};

bs::test::ShellResult run(const std::string& args) {
  return bs::test::shell(kExe + " " + args);
}

int decoded_frames(const std::string& mp4) {
  auto r = bs::test::shell(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames -of csv=p=0 '" +
      mp4 + "' 2>/dev/null");
  if (r.code != 0) return -1;
  try {
    return std::stoi(r.out);
  } catch (...) {
    return 0;  // "N/A": the header only, no frame yet
  }
}

using bs::test::spawn;

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string w; in >> w;) v.push_back(w);
  return v;
}

double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST(Faults, DiskFullDuringSimulateKeepsTheEarlierRun) {
  SmallDisk disk("full-simulate", 512 * 1024);
  const std::string out = disk.dir() + "/run";
  // A short run fits; a long recorded one does not.
  auto r = disk.run("simulate " + kDefault + " --out " + out + " --duration 0.5");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto before = files_of(out);
  ASSERT_EQ(manifest_problem(out, bs::kRunManifest), "");
  r = disk.run("simulate " + kDefault + " --out " + out + " --duration 60 --record");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(out + "/"), std::string::npos) << "names the path: " << r.out;
  EXPECT_NE(r.out.find(disk.cause()), std::string::npos) << "names the cause: " << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  EXPECT_EQ(files_of(out), before) << "the earlier run is untouched";
  EXPECT_EQ(manifest_problem(out, bs::kRunManifest), "");
  EXPECT_FALSE(has_temporaries(out));
}

TEST(Faults, DiskFullDuringRenderAndScript) {
  SmallDisk disk("full-render", 160 * 1024);
  const std::string out = disk.dir() + "/render";
  auto r = disk.run("render " + kDefault + " --out " + out +
                    " --width 320 --height 180 --fps 10 --duration 4 --png-every 2");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(out + "/"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(disk.cause()), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  // Every PNG under its final name is whole; the fragmented MP4 decodes.
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().extension() == ".png") {
      ++pngs;
      EXPECT_NO_THROW(bs::capture::read_png(e.path().string())) << e.path();
    }
  EXPECT_GE(pngs, 1);
  EXPECT_GE(decoded_frames(out + "/video.mp4"), 0) << "the MP4 stays decodable";
  EXPECT_FALSE(has_temporaries(out));
  EXPECT_NE(manifest_problem(out, bs::kRenderManifest), "") << "no manifest for a failed render";

  // A script writing frames into the full folder: exit 2 (buoyscope.InputError), path and cause.
  const std::string py = tmpdir("full-script") + "/frames.py";
  std::ofstream(py) << "import sys\n"
                       "sim = bs.Simulation(sys.argv[1])\n"
                       "for k in range(400):\n"
                       "    sim.advance_to(0.05 * k)\n"
                       "    sim.render(sys.argv[2] + '/f%03d.png' % k, width=320, height=180)\n";
  const std::string sdir = disk.dir() + "/script";
  fs::create_directories(sdir);
  r = disk.run("script " + py + " " + kDefault + " " + sdir);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(sdir + "/f"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(disk.cause()), std::string::npos) << r.out;
  for (const auto& e : fs::directory_iterator(sdir)) {
    if (e.path().extension() == ".png") {
      EXPECT_NO_THROW(bs::capture::read_png(e.path().string())) << e.path();
    }
  }
}

// A sweep file of `cases` clutch torques over default.toml, `seconds` of simulated time each.
std::string sweep_file(const std::string& name, int cases, double seconds) {
  const std::string path = tmpdir(name) + "/sweep.toml";
  std::ofstream f(path);
  f << "base = \"" << kDefault << "\"\n[set]\n\"solver.duration\" = " << seconds
    << "\n[[axis]]\nkey = \"pto.torque\"\nlinspace = [0.05, 0.2, " << cases << "]\n";
  return path;
}

// Every regular file under a folder, recursively, with its bytes.
std::map<std::string, std::string> tree_of(const std::string& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).string()] = slurp(e.path().string());
  return m;
}

TEST(Faults, DiskFullDuringSweep) {
  SmallDisk disk("full-sweep", 512 * 1024);
  // An earlier sweep that fits, then one whose run.h5 files do not (each about 580 kB).
  const std::string small = sweep_file("sweep-small", 2, 0.2);
  const std::string earlier = disk.dir() + "/earlier";
  auto r = disk.run("sweep " + small + " --out " + earlier + " --format csv");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto before = tree_of(earlier);
  const std::string big = sweep_file("sweep-big", 3, 4.0);
  const std::string out = disk.dir() + "/sweep";
  r = disk.run("sweep " + big + " --out " + out + " -j 2 --format both");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(out + "/"), std::string::npos) << "names the path: " << r.out;
  EXPECT_NE(r.out.find(disk.cause()), std::string::npos) << "names the cause: " << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("exit 4"), std::string::npos) << "no worker crashed: " << r.out;
  // Each case is done with a run folder matching its manifest, failed with the cause, or pending.
  int failed = 0;
  for (const auto& e : fs::directory_iterator(out + "/cases")) {
    const std::string c = e.path().string();
    EXPECT_FALSE(has_temporaries(c)) << c;
    if (fs::exists(c + "/done.json")) {
      EXPECT_EQ(manifest_problem(c, bs::kRunManifest), "") << c;
    } else {
      // Failed with the cause in failed.json and the report ("cID FAILED (exit 2): ..."), or
      // pending (no marker: a rerun runs it) when the sweep stopped because even a failed.json
      // did not fit ("buoyscope sweep: error: PATH: write failed (CAUSE)").
      ++failed;
      const std::string id = e.path().filename().string();
      if (fs::exists(c + "/failed.json")) {
        const std::string why = slurp(c + "/failed.json");
        EXPECT_NE(why.find(disk.cause()), std::string::npos) << c << ": " << why;
      } else {
        EXPECT_NE(r.out.find("buoyscope sweep: error: " + out + "/"), std::string::npos)
            << id << " has no marker but the sweep did not stop:\n"
            << r.out;
      }
    }
  }
  EXPECT_GE(failed, 1);
  EXPECT_EQ(tree_of(earlier), before) << "the earlier sweep is untouched";
}

TEST(Faults, UnwritableOutputFolder) {
  const bool root = geteuid() == 0;
  SmallDisk ro("read-only", 64 * 1024, true);
  std::string dir = ro.dir(), cause = "Read-only file system";
  if (!ro.mounted()) {
    if (root) GTEST_SKIP() << "root without mount permission: no unwritable folder to test";
    chmod(dir.c_str(), 0555);
    cause = "Permission denied";
  }
  const std::string py = tmpdir("ro-script") + "/one.py";
  std::ofstream(py) << "import sys\nsim = bs.Simulation(sys.argv[1])\n"
                       "sim.render(sys.argv[2] + '/one.png', width=64, height=36)\n";
  for (const std::string& cmd :
       {"simulate " + kDefault + " --duration 0.2 --out " + dir,
        "simulate " + kDefault + " --duration 0.2 --out " + dir + "/sub",
        "render " + kDefault + " --duration 0.2 --width 64 --height 36 --out " + dir,
        "script " + py + " " + kDefault + " " + dir,
        "sweep " + sweep_file("ro-sweep", 2, 0.2) + " --out " + dir,
        "sweep " + sweep_file("ro-sweep-sub", 2, 0.2) + " --out " + dir + "/sub"}) {
    auto r = run(cmd);
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find(dir), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(cause), std::string::npos) << r.out;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Faults, RerunLeavesNoStaleFile) {
  const std::string d = tmpdir("stale");
  const std::string small = " --width 64 --height 36 --fps 10 ";
  ASSERT_EQ(run("simulate " + kDefault + " --out " + d + " --duration 1 --record").code, 0);
  auto r = run("render " + d + small + "--png-every 2 --video old.mp4");
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_TRUE(fs::exists(d + "/frame_000002.png"));
  // A second render with other outputs replaces the first one's.
  r = run("render " + d + small + "--png-every 5 --no-video");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(fs::exists(d + "/frame_000002.png"));
  EXPECT_FALSE(fs::exists(d + "/old.mp4"));
  EXPECT_TRUE(fs::exists(d + "/frame_000005.png"));
  EXPECT_EQ(manifest_problem(d, bs::kRenderManifest), "");
  // A new simulation without --record: the earlier recording and the renders drawn from it go.
  r = run("simulate " + kDefault + " --out " + d + " --duration 1 --set pto.torque=0.3");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("removed the earlier run's"), std::string::npos) << r.out;
  std::vector<std::string> names;
  for (const auto& [n, bytes] : files_of(d)) names.push_back(n);
  EXPECT_EQ(names,
            (std::vector<std::string>{"run.h5", "run.manifest", "scenario.resolved.toml",
                                      "summary.json", "timeseries.columns.csv", "timeseries.csv"}));
  EXPECT_EQ(manifest_problem(d, bs::kRunManifest), "");
  r = run("render " + d + " --no-video");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("without --record"), std::string::npos) << r.out;
}

// The names of the files that differ between two folders' contents ("" when none).
std::string differing(const std::map<std::string, std::string>& a,
                      const std::map<std::string, std::string>& b) {
  std::string out;
  for (const auto& [n, bytes] : a)
    if (!b.count(n) || b.at(n) != bytes) out += " " + n;
  for (const auto& [n, bytes] : b)
    if (!a.count(n)) out += " " + n + "(missing)";
  return out;
}

bool temporary(const std::string& name) {
  return name.size() > 4 && name.substr(name.size() - 4) == ".tmp";
}

TEST(Faults, SigkillLeavesOnlyCompleteFilesAndARerunRecovers) {
  // Reference: the uninterrupted run. The folder killed into holds an earlier, different run, so
  // each file found afterwards must equal the earlier run's or the reference's byte for byte.
  // (One folder throughout: scenario.resolved.toml names it.)
  const std::string d = tmpdir("kill");
  const std::string args = kDefault + " --duration 5 --record --set render.fps=10";
  double wall = 0;
  wall = seconds_of([&] { ASSERT_EQ(run("simulate " + args + " --out " + d).code, 0); });
  const auto reference = files_of(d);
  std::mt19937 rng(16);
  for (int trial = 0; trial < 3; ++trial) {
    ASSERT_EQ(run("simulate " + kDefault + " --duration 2 --record --set render.fps=10 " +
                  "--set waves.amplitude=0.02 --out " + d)
                  .code,
              0);
    const auto earlier = files_of(d);
    const double delay = std::uniform_real_distribution<double>(0, wall)(rng);
    const pid_t pid = spawn(split(kExe + " simulate " + args + " --out " + d), d + "/../kill.log");
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    for (const auto& [name, bytes] : files_of(d)) {
      if (temporary(name)) continue;  // not under a final name
      const bool as_earlier = earlier.count(name) && earlier.at(name) == bytes;
      const bool as_reference = reference.count(name) && reference.at(name) == bytes;
      EXPECT_TRUE(as_earlier || as_reference)
          << name << " after SIGKILL at " << delay << " s is neither the earlier run's nor "
          << "the complete new one";
    }
    // A manifest that matches its folder is one of the two runs' (never a mix).
    if (manifest_problem(d, bs::kRunManifest).empty()) {
      const std::string m = slurp(d + "/run.manifest");
      EXPECT_TRUE(m == earlier.at("run.manifest") || m == reference.at("run.manifest"));
    }
    // The rerun recovers: the reference's files exactly, nothing else.
    auto r = run("simulate " + args + " --out " + d);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(differing(files_of(d), reference), "") << "after SIGKILL at " << delay << " s";
  }

  // render: each PNG under its final name is the uninterrupted render's; the MP4 decodes.
  const std::string rd = tmpdir("kill-render");
  const std::string rargs =
      kDefault + " --width 96 --height 54 --fps 10 --duration 4 --png-every 1 --out " + rd;
  wall = seconds_of([&] { ASSERT_EQ(run("render " + rargs).code, 0); });
  const auto rendered = files_of(rd);
  for (int trial = 0; trial < 2; ++trial) {
    fs::remove_all(rd);
    fs::create_directories(rd);
    const double delay = std::uniform_real_distribution<double>(0, wall)(rng);
    const pid_t pid = spawn(split(kExe + " render " + rargs), rd + "/../kill.log");
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    for (const auto& [name, bytes] : files_of(rd)) {
      if (name == "video.mp4" || temporary(name)) continue;
      EXPECT_TRUE(rendered.count(name) && rendered.at(name) == bytes)
          << name << " after SIGKILL at " << delay << " s";
    }
    if (fs::exists(rd + "/video.mp4")) {
      EXPECT_GE(decoded_frames(rd + "/video.mp4"), 0) << "after SIGKILL at " << delay << " s";
    }
    auto r = run("render " + rargs);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(manifest_problem(rd, bs::kRenderManifest), "");
    EXPECT_FALSE(has_temporaries(rd));
    EXPECT_EQ(differing(files_of(rd), rendered), "") << "the rerun renders the same files";
  }
}

TEST(Faults, FlippedBitInARecordedRunIsReported) {
  const std::string d = tmpdir("flip");
  ASSERT_EQ(run("simulate " + kDefault + " --out " + d + " --duration 1 --record").code, 0);
  const std::string rec = d + "/frames.bsrec", good = slurp(rec);
  auto flip = [](const std::string& path, size_t at) {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(at));
    char c = 0;
    f.read(&c, 1);
    c ^= 0x04;
    f.seekp(static_cast<std::streamoff>(at));
    f.write(&c, 1);
  };
  flip(rec, good.size() / 2);
  auto r = run("render " + d + " --no-video --png-every 1 --width 64 --height 36");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("frames.bsrec: checksum mismatch"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d + "/frame_000000.png")) << "nothing drawn from a corrupt run";
  flip(rec, good.size() / 2);  // back
  flip(d + "/timeseries.csv", 300);
  r = run("render " + d + " --no-video");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("timeseries.csv: checksum mismatch"), std::string::npos) << r.out;
}

TEST(Faults, NonFiniteStateStopsTheRunAndKeepsPartialOutputs) {
  // A 0.5 s step on the default buoy in 0.5 Hz waves (4 steps per wave period: allowed, with a
  // warning) against its ~1 s natural periods: the explicit integration blows up (at 18.5 s
  // without the mean drift force; with it this run happens to stay finite to 30 s).
  const std::string d = tmpdir("nan");
  auto r = run("simulate " + kDefault + " --out " + d +
               " --duration 30 --record --set solver.dt=0.5 --set waves.frequency_hz=0.5"
               " --set hydro.cummins.drift=none");
  EXPECT_EQ(r.code, 3) << r.out;
  for (const char* what :
       {"model error: at t = ", "non-finite", "likely parameter: solver.dt", "marked partial"})
    EXPECT_NE(r.out.find(what), std::string::npos) << what << "\n" << r.out;
  const std::string summary = slurp(d + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"partial\""), std::string::npos) << summary;
  EXPECT_EQ(manifest_problem(d, bs::kRunManifest), "");
  const auto m = bs::read_manifest(d, bs::kRunManifest);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->partial());
  // The time series stops at the last finite state and holds only finite numbers.
  std::istringstream csv(slurp(d + "/timeseries.csv"));
  std::string line;
  std::getline(csv, line);
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
    EXPECT_EQ(line.find("inf"), std::string::npos) << line;
  }
  EXPECT_GT(rows, 10);
  EXPECT_LT(rows, 30 * 20);
  // The partial recording renders, with a note.
  r = run("render " + d + " --no-video --width 64 --height 36 --png-every 1000");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("partial run"), std::string::npos) << r.out;
}

TEST(Faults, RecordedRunRefusesPhysicsKeys) {
  const std::string d = tmpdir("replay-set");
  ASSERT_EQ(run("simulate " + kDefault + " --out " + d + " --duration 0.5 --record").code, 0);
  auto r = run("render " + d + " --set pto.torque=0.3 --no-video");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--set pto.torque=0.3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("only render.* keys"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d + "/render.resolved.toml"));
  r = run("render " + d + " --set render.hud=true --no-video --width 64 --height 36");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(slurp(d + "/render.resolved.toml").find("hud = true"), std::string::npos);
  EXPECT_NE(slurp(d + "/render.resolved.toml").find("torque = 0.17"), std::string::npos);
}

// Ctrl-C during `simulate --record`: the run stops at the next sample, writes every output up to
// it (summary.json "status": "interrupted" with the time reached, the manifest last, partial),
// exits 130 with a message; the recording renders. (Failed before 2026-12-25: exit 130 with no
// message and only timeseries.csv.tmp.)
TEST(Faults, InterruptedSimulateKeepsItsOutputs) {
  const std::string d = tmpdir("sigint-simulate");
  const std::string log = d + ".log";
  const pid_t pid = spawn(split(kExe + " simulate " + kDefault + " --out " + d +
                                " --duration 100000 --record --progress plain"),
                          log);
  // Wait until the run has written some samples (its temporary time series grows).
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::error_code ec;
    if (fs::file_size(d + "/timeseries.csv.tmp", ec) > 200000 && !ec) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st)) << slurp(log);
  EXPECT_EQ(WEXITSTATUS(st), 130) << slurp(log);
  const std::string err = slurp(log);
  EXPECT_NE(err.find("interrupted at t = "), std::string::npos) << err;
  EXPECT_NE(err.find("simulate: stopped at "), std::string::npos) << err;
  const std::string summary = slurp(d + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"stopped_at_s\": "), std::string::npos) << summary;
  EXPECT_EQ(manifest_problem(d, bs::kRunManifest), "");
  const auto m = bs::read_manifest(d, bs::kRunManifest);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->partial());
  EXPECT_FALSE(has_temporaries(d));
  for (const char* f : {"timeseries.csv", "run.h5", "frames.bsrec", "scenario.resolved.toml"})
    EXPECT_TRUE(fs::exists(d + "/" + f)) << f;
  const auto r = run("render " + d + " --no-video --width 64 --height 36 --png-every 100000");
  EXPECT_EQ(r.code, 0) << r.out;
}
