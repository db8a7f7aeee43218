// The rough edges a new user hits, each through the real binary: --version, help CMD and "did you
// mean"; `script FILE.py --help` reaches the script; ranges printed as written; progress lines
// when stderr is not a terminal (and --progress none|plain|bar); no "-0" in the CSV or the JSON;
// the column description file; the too-short-window warning; a mesh hull starting at its
// calm-water equilibrium; the irregular-sea summary and component file (which reproduces the sea
// as a spectrum-file); `golden check` naming where a failing case's images are; `plot` on a run
// and on a sweep table; `export` in every format.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/files.hpp"
#include "common/shell.hpp"

namespace fs = std::filesystem;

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

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// The number after "key": in a JSON text.
double json_number(const std::string& json, const std::string& key) {
  const size_t p = json.find("\"" + key + "\":");
  if (p == std::string::npos) return NAN;
  return std::stod(json.substr(p + key.size() + 3));
}

const std::string kScen = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml";

}  // namespace

TEST(Usability, VersionHelpAndDidYouMean) {
  const Result v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_TRUE(std::regex_search(v.out, std::regex("^buoyscope [0-9]+\\.[0-9]+\\.[0-9]+\n$")))
      << v.out;
  const Result h = run("help export");
  EXPECT_EQ(h.code, 0);
  EXPECT_TRUE(has(h.out, "usage: buoyscope export RUN_DIR")) << h.out;
  EXPECT_EQ(run("help plot").out, run("plot --help").out);
  const Result d = run("simulat x.toml");
  EXPECT_EQ(d.code, 2);
  EXPECT_TRUE(has(d.out, "unknown command 'simulat' (did you mean 'simulate'?)")) << d.out;
  EXPECT_TRUE(has(run("expor").out, "did you mean 'export'")) << run("expor").out;
  EXPECT_FALSE(has(run("zzzzzzzz").out, "did you mean"));
  // A radians key given degrees is refused with the conversion (it used to run as 86 rad).
  const Result deg = run("simulate " + kScen + " --duration 1 --set pendulum.initial_angle=86");
  EXPECT_EQ(deg.code, 2);
  EXPECT_TRUE(has(deg.out,
                  "pendulum.initial_angle = 86 is out of range; allowed: [-6.2832, "
                  "6.2832] rad (a value in radians; if 86 was meant in degrees, that is "
                  "1.501 rad)"))
      << deg.out;
  // Options, sections and choices get the same help.
  const Result o = run("simulate " + kScen + " --durations 3");
  EXPECT_EQ(o.code, 2);
  EXPECT_TRUE(has(o.out, "unexpected argument '--durations' (did you mean '--duration'?)"))
      << o.out;
  const std::string d2 = tmpdir("didyoumean");
  write(d2 + "/wave.toml", "[wave]\namplitude = 0.01\n");
  const Result sec = run("simulate " + d2 + "/wave.toml --duration 1 --out " + d2 + "/o");
  EXPECT_EQ(sec.code, 2);
  EXPECT_TRUE(has(sec.out, "wave.toml:1: unknown section [wave] (did you mean [waves]?)"))
      << sec.out;
  const Result cam = run("render " + kScen + " --camera sid --duration 1 --out " + d2 + "/r.mp4");
  EXPECT_EQ(cam.code, 2);
  EXPECT_TRUE(has(cam.out, "\"sid\" is not one of the choices (did you mean \"side\"?)"))
      << cam.out;
  for (const char* c : {"export", "plot"}) EXPECT_TRUE(has(run("--help").out, c)) << c;
}

TEST(Usability, ScriptGetsItsOwnHelp) {
  const std::string d = tmpdir("script_help");
  write(d + "/s.py", "import sys\nprint('ARGV', sys.argv[1:])\n");
  const Result r = run("script " + d + "/s.py --help -x");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "ARGV ['--help', '-x']")) << r.out;
  EXPECT_FALSE(has(r.out, "usage: buoyscope"));
  EXPECT_TRUE(has(run("script --help").out, "usage: buoyscope script"));
}

TEST(Usability, RangesPrintedAsWritten) {
  const Result a = run("simulate " + kScen + " --duration -3");
  EXPECT_EQ(a.code, 2);
  EXPECT_TRUE(has(a.out, "--duration -3: out of range [0, 1000000]")) << a.out;
  const Result b = run("simulate " + kScen + " --set pendulum.mass=-3");
  EXPECT_EQ(b.code, 2);
  EXPECT_TRUE(has(b.out, "pendulum.mass = -3 is out of range; allowed: [0, 1000000] kg")) << b.out;
  const Result c = run("simulate " + kScen + " --set waves.amplitude=0.0321e3");
  EXPECT_TRUE(has(c.out, "waves.amplitude = 32.1 is out of range; allowed: [0, 10] m")) << c.out;
}

TEST(Usability, ProgressLinesWithoutATerminal) {
  const std::string d = tmpdir("progress");
  // popen: stderr is a pipe, not a terminal.
  const Result a = run("simulate " + kScen + " --duration 2 --out " + d + "/a");
  EXPECT_EQ(a.code, 0);
  int lines = 0;
  for (int p = 10; p <= 100; p += 10)
    lines += has(a.out, "simulate: " + std::string(p < 100 ? " " : "") + std::to_string(p) + "% (");
  EXPECT_EQ(lines, 10) << a.out;
  EXPECT_FALSE(has(a.out, "\r"));
  const Result n = run("simulate " + kScen + " --duration 2 --progress none --out " + d + "/b");
  EXPECT_FALSE(has(n.out, "% (")) << n.out;
  const Result b = run("simulate " + kScen + " --duration 2 --progress bar --out " + d + "/c");
  EXPECT_TRUE(has(b.out, "\rsimulate [")) << b.out;
  EXPECT_EQ(run("simulate " + kScen + " --progress loud").code, 2);
  EXPECT_TRUE(has(run("simulate " + kScen + " --progress loud").out, "auto, bar, plain or none"));
}

TEST(Usability, NoNegativeZeroAndColumnDescription) {
  const std::string d = tmpdir("negzero");
  // Calm water, no pendulum motion: many exact zeros, some of them negative in the arithmetic.
  ASSERT_EQ(
      run("simulate " + kScen +
          " --duration 1 --progress none --set waves.type=none --set pendulum.initial_angle=0 "
          "--out " +
          d)
          .code,
      0);
  const std::string csv = slurp(d + "/timeseries.csv"), json = slurp(d + "/summary.json");
  EXPECT_FALSE(std::regex_search(csv, std::regex("(^|,)-0(,|\n)"))) << "CSV has -0";
  EXPECT_FALSE(std::regex_search(json, std::regex("[ \\[]-0[,}\\]\n]"))) << json;
  const std::string desc = slurp(d + "/timeseries.columns.csv");
  EXPECT_EQ(desc.substr(0, 22), "name,unit,description\n");
  const std::string header = csv.substr(0, csv.find('\n'));
  std::string names;
  std::istringstream in(desc);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line))
    names += (names.empty() ? "" : ",") + line.substr(0, line.find(','));
  EXPECT_EQ(names, header);
  EXPECT_TRUE(has(desc, "pto_power,\"W\",")) << desc;
  EXPECT_TRUE(has(desc, "wave_elevation,\"m\",\"incident wave elevation eta0 at the hull's"));
}

TEST(Usability, ShortWindowIsFlagged) {
  const std::string d = tmpdir("short");
  const Result r = run("simulate " + kScen + " --duration 4 --progress none --out " + d);
  EXPECT_EQ(r.code, 0);
  EXPECT_TRUE(has(r.out, "warning: the analysis window holds")) << r.out;
  EXPECT_TRUE(has(slurp(d + "/summary.json"), "\"window_warning\": \"the analysis window holds"));
  const Result ok = run("simulate " + kScen + " --duration 16 --progress none --out " + d + "/l");
  EXPECT_FALSE(has(ok.out, "warning:")) << ok.out;
  EXPECT_FALSE(has(slurp(d + "/l/summary.json"), "window_warning"));
}

// A time step too coarse for the motion: the energy balance is off by half of its largest flow
// (measured 39.95 of 81.37 J at 4 steps a period), so the run says so on stderr and in its
// summary; the default step (balance within 0.001 %) says nothing (the test above).
TEST(Usability, CoarseStepIsWarnedThroughTheEnergyBalance) {
  const std::string d = tmpdir("coarse_step");
  const Result r = run("simulate " + kScen + " --duration 20 --progress none --set " +
                       "solver.steps_per_period=4 --out " + d);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "warning: the energy balance is off by")) << r.out;
  EXPECT_TRUE(has(slurp(d + "/summary.json"), "\"energy_warning\": \"the energy balance is off"));
  // The step itself is named: 4 steps per period warns, a solver.dt of less than 4 is refused.
  EXPECT_TRUE(has(r.out, "warning: the time step 0.2778 s is only 4 steps per wave period"))
      << r.out;
  EXPECT_TRUE(has(slurp(d + "/summary.json"), "\"step_warning\": "));
  const Result c = run("simulate " + kScen + " --duration 20 --progress none --set solver.dt=0.5" +
                       " --out " + d + "/c");
  EXPECT_EQ(c.code, 2) << c.out;
  EXPECT_TRUE(has(c.out, "solver.dt = 0.5 s is 2.22 steps per wave period (1.111 s); at least 4"))
      << c.out;
  const Result ok = run("simulate " + kScen + " --duration 2 --progress none --out " + d + "/ok");
  EXPECT_FALSE(has(ok.out, "steps per wave period")) << ok.out;
}

TEST(Usability, MeshHullStartsAtEquilibrium) {
  const std::string d = tmpdir("mesh_eq");
  const std::string mesh = std::string(BUOYSCOPE_SOURCE_DIR) + "/tests/golden/meshes/spar.obj";
  const std::string base =
      "simulate " + kScen + " --duration 3 --progress none --set " +
      "hull.shape=mesh --set hull.file='\"" + mesh +
      "\"' --set pendulum.enabled=false --set waves.type=none" +
      " --set hydro.model=froude-krylov";  // the shipped database is not the spar's
  const Result r = run(base + " --out " + d + "/a");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r.out, "initial.position: calm-water equilibrium, z = ")) << r.out;
  const std::string js = slurp(d + "/a/summary.json");
  EXPECT_TRUE(has(js, "\"initial_position_is_equilibrium\": true")) << js;
  // At equilibrium in calm water the hull stays put: heave amplitude tiny.
  EXPECT_LT(json_number(js, "heave_amplitude_m"), 1e-4) << js;
  // The hydrostatics command computes the same equilibrium heave.
  const Result h = run("hydrostatics " + kScen + " --set hull.shape=mesh --set hull.file='\"" +
                       mesh + "\"' --set pendulum.enabled=false --set initial.position=[0,0,0]");
  ASSERT_EQ(h.code, 0) << h.out;
  const double z_eq = json_number(h.out, "heave");
  const size_t p = js.find("\"initial_position_m\": [");
  const std::string tail = js.substr(p + 23);
  const double z0 = std::stod(tail.substr(tail.rfind(',', tail.find(']')) + 1));
  EXPECT_NEAR(z0, z_eq, 1e-7) << h.out;
  // An explicit position is respected; "equilibrium" without a restoring model is an error.
  const Result e = run(base + " --set initial.position=[0,0,0.01] --out " + d + "/b");
  EXPECT_TRUE(has(slurp(d + "/b/summary.json"), "\"initial_position_is_equilibrium\": false"));
  EXPECT_FALSE(has(e.out, "calm-water equilibrium"));
  const Result v =
      run(base + " --set hydro.model=none --set initial.position=equilibrium --out " + d + "/c");
  EXPECT_EQ(v.code, 2);
  EXPECT_TRUE(has(v.out, "initial.position = \"equilibrium\" needs a hydro model with a restoring"))
      << v.out;
  const Result w = run(base + " --set initial.position=upright --out " + d + "/c");
  EXPECT_EQ(w.code, 2);
  EXPECT_TRUE(has(w.out, "\"auto\", \"equilibrium\" or 3 numbers")) << w.out;
}

TEST(Usability, IrregularSeaSummaryAndComponentFile) {
  const std::string d = tmpdir("irregular");
  const std::string sea =
      " --set waves.type=jonswap --set waves.components=12 --set waves.seed=3"
      " --set waves.hs=0.05 --set waves.tp=1.2 --set solver.steps_per_period=40";
  const Result r =
      run("simulate " + kScen + " --duration 14 --progress none --out " + d + "/a" + sea);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string js = slurp(d + "/a/summary.json");
  EXPECT_TRUE(has(js,
                  "\"sea_state\": {\"type\": \"jonswap\", \"discretization\": "
                  "\"equal-frequency\", \"components\": 12"))
      << js;
  const double hs = json_number(js, "hs_m"), tp = json_number(js, "tp_s");
  const double te = json_number(js, "te_s"), J = json_number(js, "wave_power_per_metre_w_m");
  EXPECT_NEAR(hs, 0.05, 0.003);
  const double df = 2.5 / 1.2 / 12;               // band [0.5, 3] fp in 12 components
  EXPECT_NEAR(1 / tp, 1 / 1.2, 0.5 * df + 1e-9);  // the component nearest the peak
  EXPECT_LT(te, tp);
  EXPECT_GT(te, 0.8 * tp);
  // Deep water: J = rho g^2 / (64 pi) Hs^2 Te (the component sum gives it exactly).
  EXPECT_NEAR(J, 1000 * 9.81 * 9.81 / (64 * M_PI) * hs * hs * te, 1e-6 * J);
  const double P = json_number(js, "mean_power_w"), cw = json_number(js, "capture_width_m");
  EXPECT_GT(P, 0);
  EXPECT_NEAR(cw, P / J, 1e-9 * cw + 1e-12);
  EXPECT_NEAR(json_number(js, "repeat_period_s"), 1 / df, 1e-6);
  EXPECT_TRUE(has(js, "\"pitch_rao_rad_per_rad\": null"));
  // wave_components.csv reproduces the sea as a spectrum-file: with the same time step, no ramp
  // and a window of one repeat period (a file's reference period is its peak component's, so
  // the defaults of dt, ramp and window would differ), the same run.
  const std::string comp = d + "/a/wave_components.csv";
  ASSERT_TRUE(fs::exists(comp));
  const std::string same =
      " --duration 12 --progress none --set solver.dt=0.025"
      " --set waves.ramp_periods=0";
  ASSERT_EQ(run("simulate " + kScen + same + sea + " --out " + d + "/s").code, 0);
  const Result f = run("simulate " + kScen + same + " --out " + d +
                       "/b --set waves.type=spectrum-file --set waves.file='\"" + comp + "\"'");
  ASSERT_EQ(f.code, 0) << f.out;
  const std::string js2 = slurp(d + "/s/summary.json"), jb = slurp(d + "/b/summary.json");
  EXPECT_NEAR(json_number(jb, "hs_m"), hs, 1e-12);
  EXPECT_NEAR(json_number(jb, "te_s"), te, 1e-12);
  EXPECT_NEAR(json_number(jb, "repeat_period_s"), json_number(js2, "repeat_period_s"), 1e-9);
  EXPECT_NEAR(json_number(jb, "mean_power_w"), json_number(js2, "mean_power_w"),
              1e-6 * json_number(js2, "mean_power_w"));
  EXPECT_FALSE(fs::exists(d + "/c/wave_components.csv"));
  ASSERT_EQ(run("simulate " + kScen + " --duration 1 --progress none --out " + d + "/c").code, 0);
  EXPECT_FALSE(fs::exists(d + "/c/wave_components.csv"));  // a regular wave: none
}

TEST(Usability, GoldenFailureNamesItsImages) {
  const std::string d = tmpdir("golden");
  write(d + "/list.toml", "baselines = \".\"\n[[case]]\nname = \"c\"\nscenario = \"" + kScen +
                              "\"\ntimes = [0.0]\ncameras = [\"top\"]\nwidth = 64\nheight = 36\n"
                              "set = [\"render.hud=false\"]\n");
  ASSERT_EQ(run("golden update " + d + "/list.toml").code, 0);
  // Another scene for the same name: the check fails and says where the images are.
  write(d + "/list.toml", "baselines = \".\"\n[[case]]\nname = \"c\"\nscenario = \"" + kScen +
                              "\"\ntimes = [0.0]\ncameras = [\"side\"]\nwidth = 64\nheight = 36\n"
                              "set = [\"render.hud=false\"]\n");
  const Result r = run("golden check " + d + "/list.toml --out " + d + "/out");
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(has(r.out, "FAILED  c: ")) << r.out;
  EXPECT_TRUE(has(r.out, "images: " + d + "/out/c/diff.png, actual.png, baseline.png")) << r.out;
  EXPECT_TRUE(fs::exists(d + "/out/c/diff.png"));
}

TEST(Usability, PlotARunAndASweep) {
  const std::string d = tmpdir("plot");
  ASSERT_EQ(run("simulate " + kScen + " --duration 6 --progress none --out " + d +
                "/run --set waves.type=jonswap --set waves.components=20")
                .code,
            0);
  const Result r = run("plot " + d + "/run");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"motions", "surge", "pendulum", "pto", "waves", "energy"}) {
    for (const char* ext : {".png", ".pdf"})
      EXPECT_GT(fs::file_size(d + "/run/plots/" + f + ext), 5000u) << f << ext;
    // Every axis labelled with a unit: "name [unit]".
    const size_t p = r.out.find(std::string("figure ") + f + ":");
    ASSERT_NE(p, std::string::npos) << r.out;
    const std::string line = r.out.substr(p, r.out.find('\n', p) - p);
    const std::string axes = line.substr(line.find("axes: ") + 6);
    std::istringstream in(axes);
    std::string label;
    int labels = 0;
    while (std::getline(in, label, '|')) {
      if (label.find_first_not_of(' ') == std::string::npos) continue;  // shared x: no label
      ++labels;
      EXPECT_TRUE(std::regex_search(label, std::regex("\\[[^\\]]+\\]"))) << f << ": " << label;
    }
    EXPECT_GE(labels, 2) << line;
  }
  EXPECT_TRUE(has(r.out, "figure waves:")) << r.out;
  EXPECT_TRUE(has(r.out, "spectral density [m^2/Hz]")) << r.out;
  // A sweep table of the sweeps' shape (case, status, axis keys, summary scalars), written here.
  fs::create_directories(d + "/sweep");
  write(d + "/sweep/sweep.csv",
        "case,status,pto.torque,waves.frequency_hz,mean_power_w,capture_width_ratio,"
        "drift_speed_m_s\n"
        "c0,ok,0.1,0.8,0.010,0.02,0.001\nc1,ok,0.2,0.8,0.015,0.03,0.002\n"
        "c2,ok,0.1,0.9,0.012,0.025,0.0015\nc3,failed,0.2,0.9,,,\n");
  const Result s = run("plot " + d + "/sweep --out " + d + "/sweep_plots");
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_GT(fs::file_size(d + "/sweep_plots/sweep.png"), 5000u);
  EXPECT_TRUE(has(s.out, "pto.torque [N m]")) << s.out;
  EXPECT_TRUE(has(s.out, "mean_power_w [W]")) << s.out;
  EXPECT_EQ(run("plot " + d + "/nope").code, 2);
}

TEST(Usability, ExportEveryFormat) {
  const std::string d = tmpdir("export");
  ASSERT_EQ(run("simulate " + kScen + " --duration 1 --record --progress none --out " + d).code, 0);
  for (const char* f : {"gltf", "glb", "obj", "ply"}) {
    const Result r = run(std::string("export ") + d + " --time 0.5 --format " + f);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(has(r.out, "5 meshes: hull wetted pendulum_arm pendulum_bob free_surface"))
        << r.out;
    EXPECT_TRUE(has(r.out, "frames.bsrec (frame 15)")) << r.out;  // 0.5 s at 30 frames/s
    EXPECT_TRUE(fs::exists(d + "/export/t0.5." + f));
  }
  EXPECT_TRUE(fs::exists(d + "/export/t0.5.bin") && fs::exists(d + "/export/t0.5.mtl"));
  // Not a frame time: simulated again; same meshes.
  const Result s = run("export " + d + " --time 0.51 --format obj --out " + d + "/x/m.obj");
  EXPECT_EQ(s.code, 0) << s.out;
  EXPECT_TRUE(has(s.out, "simulated to t = 0.51 s"));
  EXPECT_EQ(run("export " + d + " --time 0.5 --format fbx").code, 2);
  EXPECT_EQ(run("export " + d + " --format obj").code, 2);
  // After the run's end: refused (it used to simulate on silently).
  const Result late = run("export " + d + " --time 99 --format obj --out " + d + "/x/late.obj");
  EXPECT_EQ(late.code, 2) << late.out;
  EXPECT_TRUE(has(late.out, "--time 99: after the end of the run")) << late.out;
  EXPECT_FALSE(fs::exists(d + "/x/late.obj"));
}

// `simulate` prints a few lines (model, power, drift, energy balance) on stdout, the whole
// summary with --json (the same text as summary.json), and its warnings on stderr.
TEST(Usability, SimulatePrintsABriefSummaryOrTheJson) {
  const std::string d = tmpdir("brief");
  auto stdout_of = [](const std::string& args) {  // stderr dropped
    return bs::test::shell("{ " + std::string(BUOYSCOPE_EXE) + " " + args + " 2>/dev/null; }");
  };
  const Result b =
      stdout_of("simulate " + kScen + " --duration 20 --progress none --out " + d + "/b");
  ASSERT_EQ(b.code, 0) << b.out;
  EXPECT_EQ(std::count(b.out.begin(), b.out.end(), '\n'), 4) << b.out;
  EXPECT_TRUE(has(b.out, "mean power ")) << b.out;
  EXPECT_TRUE(has(b.out, "x Stokes")) << b.out;
  EXPECT_FALSE(has(b.out, "{")) << b.out;
  const Result j =
      stdout_of("simulate " + kScen + " --duration 20 --progress none --json --out " + d + "/j");
  ASSERT_EQ(j.code, 0);
  EXPECT_EQ(j.out, slurp(d + "/j/summary.json"));
}
