// `buoyscope ch2-map`: the Chapter 2 study with the prescribed hull motion - mean power over a
// grid of pitch phase lag and wave frequency, and bifurcation data over frequency, as CSV.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/resources.hpp"
#include "physics/ch2_study.hpp"
#include "study_args.hpp"

namespace bs::app {
namespace {

const char* kDescription =
    "Chapter 2 study (prescribed hull motion, linear-damper PTO). Default scenario:\n"
    "scenarios/prescribed-ch2.toml of buoyscope's shipped files (share/buoyscope beside the\n"
    "program; assets/scenarios in the source tree). Writes DIR/power_map.csv\n"
    "(lag_deg,frequency_hz,mean_power_w; mean power = energy absorbed over the simulated N "
    "periods\n"
    "/ time) and DIR/bifurcation.csv (frequency_hz,initial_angle,period_index,eta7_dot: pendulum\n"
    "rate sampled once per forcing period after the transient periods).\n"
    "Ctrl-C (or SIGTERM) lets the runs under way finish and starts no other: during the map,\n"
    "power_map.csv is written with every point of the grid, mean_power_w nan where its run was\n"
    "not done (bifurcation.csv not written); during the bifurcation runs, bifurcation.csv holds\n"
    "the samples of the finished runs. A line says how many finished, exit status 130; nothing\n"
    "is written for a part of which no run finished.\n";

std::string power_map_csv(const std::vector<Ch2PowerPoint>& map) {
  std::ostringstream pm;
  pm << "lag_deg,frequency_hz,mean_power_w\n";
  char line[128];
  for (const auto& p : map) {
    std::snprintf(line, sizeof line, "%.6g,%.6g,%.9g\n", p.lag_deg, p.frequency_hz, p.mean_power);
    pm << line;
  }
  return pm.str();
}

std::string bifurcation_csv(const std::vector<Ch2BifPoint>& bif) {
  std::ostringstream bf;
  bf << "frequency_hz,initial_angle,period_index,eta7_dot\n";
  char line[128];
  for (const auto& p : bif) {
    std::snprintf(line, sizeof line, "%.6g,%.6g,%d,%.9g\n", p.frequency_hz, p.initial_angle,
                  p.period_index, p.eta7_dot);
    bf << line;
  }
  return bf.str();
}

template <class Run>
std::size_t finished(const std::vector<Run>& runs) {
  return static_cast<std::size_t>(
      std::count_if(runs.begin(), runs.end(), [](const Run& r) { return r.done; }));
}

// An interrupt during the map: the grid written whole (nan where not done) once a point is.
int map_interrupted(const std::string& dir, const std::vector<Ch2PowerPoint>& map) {
  const std::size_t done = finished(map);
  const std::string file = dir + "/power_map.csv";
  if (done > 0) write_file_atomic(file, power_map_csv(map));
  std::string wrote;
  if (done > 0)
    wrote = "wrote " + file +
            (done < map.size() ? " with the other " + std::to_string(map.size() - done) + " as nan"
                               : std::string()) +
            "; the bifurcation runs not started, " + dir + "/bifurcation.csv not written";
  report_interrupted("ch2-map", "during the power map", of_text(done, map.size(), "points"), wrote);
  return kExitInterrupted;
}

// An interrupt during the bifurcation runs: the finished runs' samples (the map is complete).
int bifurcation_interrupted(const std::string& dir, const std::vector<Ch2BifRun>& runs) {
  const std::size_t done = finished(runs);
  const std::string file = dir + "/bifurcation.csv";
  if (done > 0) write_file_atomic(file, bifurcation_csv(ch2_bifurcation_samples(runs)));
  report_interrupted("ch2-map", "during the bifurcation runs", of_text(done, runs.size(), "runs"),
                     (done > 0 ? "wrote " + file + " with their samples" : file + " not written") +
                         "; " + dir + "/power_map.csv complete");
  return kExitInterrupted;
}

std::vector<double> range_list(const std::string& opt, const std::string& s) {
  std::vector<double> out;
  double a, b, st;
  char c1, c2;
  std::istringstream in(s);
  if ((in >> a >> c1 >> b >> c2 >> st) && c1 == ':' && c2 == ':' && in.eof()) {
    if (st <= 0 || b < a) throw InputError(opt + " " + s + ": need A <= B and STEP > 0");
    for (int i = 0;; ++i) {
      double x = a + i * st;
      if (x > b + 1e-9 * std::abs(st)) break;
      out.push_back(x);
      if (out.size() > 100000) throw InputError(opt + " " + s + ": too many values");
    }
    return out;
  }
  std::istringstream in2(s);
  std::string item;
  while (std::getline(in2, item, ',')) {
    char* end = nullptr;
    double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end) throw InputError(opt + " " + s + ": expected A:B:STEP or A,B,...");
    out.push_back(x);
  }
  if (out.empty()) throw InputError(opt + ": empty list");
  return out;
}

int run(Args& args) {
  auto sets = args.values("--set");
  std::string dir = args.value("--out").value_or("captures/ch2-map");
  auto lags = range_list("--lags-deg", args.value("--lags-deg").value_or("0:180:15"));
  auto freqs = range_list("--freqs-hz", args.value("--freqs-hz").value_or("0.5:1.5:0.05"));
  auto bfreqs = range_list("--bif-freqs-hz", args.value("--bif-freqs-hz").value_or("0.5:1.5:0.02"));
  auto bangles = range_list("--bif-angles", args.value("--bif-angles").value_or("0.5,1.5,2.5"));
  Ch2Options opt;
  opt.periods = static_cast<int>(args.integer("--periods", 1, 100000).value_or(10));
  opt.steps_per_period =
      static_cast<int>(args.integer("--steps-per-period", 10, 100000).value_or(1000));
  opt.bif_periods = static_cast<int>(args.integer("--bif-periods", 2, 100000).value_or(120));
  opt.bif_transient = static_cast<int>(args.integer("--bif-transient", 0, 100000).value_or(60));
  if (opt.bif_transient >= opt.bif_periods)
    throw InputError("--bif-transient must be smaller than --bif-periods");
  const ProgressMode pmode = progress_mode(args);
  const auto given = args.optional_positional();
  const std::string scenario = given ? *given : resource_path("scenarios/prescribed-ch2.toml");
  args.finish();
  for (double f : freqs)
    if (f <= 0) throw InputError("--freqs-hz: frequencies must be > 0");
  for (double f : bfreqs)
    if (f <= 0) throw InputError("--bif-freqs-hz: frequencies must be > 0");

  Scenario base = load_scenario(scenario, sets);
  make_dir(dir);
  // One progress over both parts, each run weighing its simulated periods.
  const std::size_t points = lags.size() * freqs.size(), runs = bfreqs.size() * bangles.size();
  const std::size_t samples = runs * static_cast<std::size_t>(opt.bif_periods - opt.bif_transient);
  const double map_work = static_cast<double>(points) * opt.periods;
  const double work = map_work + static_cast<double>(runs) * opt.bif_periods;
  InterruptGuard signals;  // Ctrl-C: the runs under way finish, the finished ones are written
  Progress progress("ch2-map", work, pmode, "");
  WallEstimate estimate(work);
  auto part = [&](double offset, double per_run, const std::string& what, std::size_t n) {
    return [&, offset, per_run, what, n](double done, double) {
      const double w = offset + done * per_run;
      if (estimate.update(w) && estimate.total_s() > kLongRunS)
        progress.message("ch2-map: " + estimate.text() + "; writes " + dir + "/power_map.csv (" +
                         count_text(points, "row") + ") and " + dir + "/bifurcation.csv (up to " +
                         count_text(samples, "row") + ")");
      progress.note(what + " " + short_number(done) + " of " + std::to_string(n) + " done");
      progress.update(w);
      stop_if_interrupted();  // after a run (kept), on its worker: no other run starts
    };
  };
  opt.progress = part(0, opt.periods, "power map points", points);
  std::vector<Ch2PowerPoint> map;
  try {
    ch2_power_map(map, base, lags, freqs, opt);
  } catch (const StudyInterrupted&) {
    progress.stop();
    return map_interrupted(dir, map);
  }
  write_file_atomic(dir + "/power_map.csv", power_map_csv(map));
  progress.message("wrote " + dir + "/power_map.csv (" + std::to_string(map.size()) + " points)");

  opt.progress = part(map_work, opt.bif_periods, "bifurcation runs", runs);
  std::vector<Ch2BifRun> bif_runs;
  try {
    ch2_bifurcation(bif_runs, base, bfreqs, bangles, opt);
  } catch (const StudyInterrupted&) {
    progress.stop();
    return bifurcation_interrupted(dir, bif_runs);
  }
  progress.finish();
  const auto bif = ch2_bifurcation_samples(bif_runs);
  write_file_atomic(dir + "/bifurcation.csv", bifurcation_csv(bif));
  std::cerr << "wrote " << dir << "/bifurcation.csv (" << bif.size() << " samples)\n";
  return 0;
}

Register reg({"ch2-map",
              "Ch. 2 prescribed-motion study: power map and bifurcation CSV",
              "[SCENARIO.toml]",
              kDescription,
              {set_option(),
               {"--out", "DIR", "output folder (default captures/ch2-map)"},
               {"--lags-deg", "A:B:STEP", "pitch phase lags of the map, deg (default 0:180:15)"},
               {"--freqs-hz", "A:B:STEP", "wave frequencies of the map, Hz (default 0.5:1.5:0.05)"},
               {"--periods", "N", "simulated wave periods per map point (default 10, as in Ch. 2)"},
               {"--steps-per-period", "N", "time steps per period (default 1000, as in Ch. 2)"},
               {"--bif-freqs-hz", "A:B:STEP",
                "frequencies of the bifurcation diagram, Hz (default 0.5:1.5:0.02)"},
               {"--bif-angles", "A,B,...", "initial pendulum angles, rad (default 0.5,1.5,2.5)"},
               {"--bif-periods", "N", "periods per bifurcation run (default 120)"},
               {"--bif-transient", "N", "periods left out before sampling (default 60)"},
               {"--progress", "MODE",
                "auto (default: a bar on a terminal, else a line every 10 %), bar, plain or none: "
                "the progress over the map and the bifurcation runs (weighed by their periods); a "
                "run estimated over 30 s prints its estimated wall time and outputs first"}},
              run});

}  // namespace
}  // namespace bs::app
