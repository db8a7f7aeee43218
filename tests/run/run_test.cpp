// The JSON of a run folder (run/run.cpp): summary.json of a complete run, of an interrupted run
// and of a run computed elsewhere parses with nlohmann and round-trips, whatever the run's
// strings hold (the folder, the wave component file, the caller's members: quotes, backslashes,
// newlines, UTF-8), and the strings read back are the strings given; bytes that are not UTF-8
// are written as U+FFFD.
#include "run/run.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "common/files.hpp"
#include "common/json_check.hpp"
#include "core/interrupt.hpp"
#include "core/json.hpp"

using namespace bs;

namespace {

Scenario awkward_scenario(const std::string& dir) {
  Scenario p =
      Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/" + test::kAwkwardText + ".csv";
  std::ofstream(file) << "frequency_hz,amplitude_m,phase_deg,direction_deg\n"
                         "0.8,0.02,0,0\n0.9,0.02,90,0\n";
  p.set("waves.type", std::string("spectrum-file"));
  p.set("waves.file", file);
  p.set("solver.duration", 1.0);
  p.set("output.dir", dir + "/run " + test::kAwkwardText);
  return p;
}

}  // namespace

TEST(RunJson, CompleteRunWithAwkwardStrings) {
  const Scenario p = awkward_scenario(test::fresh_tmpdir("run_json_complete"));
  const run::RunResult r = run::run_scenario(p, "default.toml");
  const auto summary = test::expect_json_file(r.dir + "/summary.json");
  EXPECT_EQ(summary["sea_state"]["file"], p.text("waves.file"));
  EXPECT_EQ(summary["sea_state"]["components"], 2);
  EXPECT_EQ(json_document(summary), r.summary_json);  // the file is the layout of its value
  EXPECT_EQ(test::expect_json_files(r.dir), 1);
}

TEST(RunJson, FileNameThatIsNotUtf8StillGivesJson) {
  // A Latin-1 file name (set through the API; a scenario file is UTF-8): the byte is written as
  // U+FFFD, so summary.json stays JSON.
  Scenario p = awkward_scenario(test::fresh_tmpdir("run_json_latin1"));
  const std::string file = p.text("waves.file"), latin1 = file + "-caf\xe9.csv";
  std::filesystem::copy_file(file, latin1);
  p.set("waves.file", latin1);
  const run::RunResult r = run::run_scenario(p, "default.toml");
  const auto summary = test::expect_json_file(r.dir + "/summary.json");
  EXPECT_EQ(summary["sea_state"]["file"], file + "-caf\xef\xbf\xbd.csv");
}

TEST(RunJson, InterruptedRunWithAwkwardStrings) {
  const Scenario p = awkward_scenario(test::fresh_tmpdir("run_json_interrupted"));
  run::RunOptions o;
  o.interruptible = true;
  o.progress = [](double t) {
    if (t >= 0.3 && !interrupt_requested()) std::raise(SIGINT);
  };
  run::RunResult r;
  {
    InterruptGuard guard;
    r = run::run_scenario(p, test::kAwkwardText + ".toml", o);
    InterruptGuard::reset();
  }
  ASSERT_TRUE(r.interrupted);
  const auto summary = test::expect_json_file(r.dir + "/summary.json");
  EXPECT_EQ(summary["status"], "interrupted");
  EXPECT_NEAR(summary["stopped_at_s"].get<double>(), r.stopped_at_s, 1e-9);
  EXPECT_TRUE(summary["samples"].is_number_integer());
  EXPECT_FALSE(summary.contains("mean_power_w"));
  EXPECT_EQ(test::expect_json_files(r.dir), 1);
}

TEST(RunJson, ComputedRunCarriesTheCallersMembers) {
  Scenario p = awkward_scenario(test::fresh_tmpdir("run_json_computed"));
  auto model = std::make_shared<const Model>(Model::build(p, "default.toml"));
  Simulation sim(model);
  std::vector<Sample> samples;
  sim.advance_to(
      1.0, model->output_rate, [&](const Sample& s) { samples.push_back(s); }, true);
  const Json extra = {{"note", test::kAwkwardText}, {"list", {1, 2.5, test::kAwkwardText}}};
  const std::string dir = p.text("output.dir");
  run::write_computed_run(p, *model, samples, sim.load_parts(), dir, "test", extra);
  const auto summary = test::expect_json_file(dir + "/summary.json");
  EXPECT_EQ(summary["window_ends"], "interpolated");
  EXPECT_EQ(summary["note"], test::kAwkwardText);
  EXPECT_EQ(summary["list"], extra["list"]);
  EXPECT_EQ(std::prev(summary.end()).key(), "list");  // the caller's members come last
}
