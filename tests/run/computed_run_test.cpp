// A run computed elsewhere written as a run folder (run::write_computed_run, the explorer's
// Save recording). Reference: `simulate` of the same scenario (run_scenario): the same samples
// give byte-identical timeseries.csv; the summary says its window ends are interpolated and
// carries the caller's members; the manifest lists every file; no sample is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/files.hpp"
#include "core/error.hpp"
#include "core/json.hpp"
#include "physics/simulation.hpp"
#include "run/run.hpp"

namespace fs = std::filesystem;
using namespace bs;

using bs::test::slurp;

namespace {

std::string tmpdir(const std::string& name) {
  return bs::test::fresh_tmpdir(name);
}

}  // namespace

TEST(ComputedRun, SameTimeSeriesAsSimulate) {
  Scenario p =
      Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
  p.set("solver.duration", 2.0);
  const std::string a = tmpdir("computed_run_simulate"), b = tmpdir("computed_run_saved");
  p.set("output.dir", a);
  run::run_scenario(p, "default.toml", {});
  auto model = std::make_shared<const Model>(Model::build(p, "default.toml"));
  Simulation sim(model);
  std::vector<Sample> samples;
  sim.advance_to(
      2.0, model->output_rate, [&](const Sample& s) { samples.push_back(s); }, true);
  p.set("output.dir", b);
  const run::RunResult r = run::write_computed_run(
      p, *model, samples, sim.load_parts(), b, "explore", {{"explorer_changes", Json::array()}});
  EXPECT_EQ(slurp(a + "/timeseries.csv"), slurp(b + "/timeseries.csv"));
  std::string resolved = slurp(b + "/scenario.resolved.toml");
  resolved.replace(resolved.find(b), b.size(), a);  // output.dir is the only difference
  EXPECT_EQ(slurp(a + "/scenario.resolved.toml"), resolved);
  const std::string summary = slurp(b + "/summary.json");
  EXPECT_NE(summary.find("\"window_ends\": \"interpolated\""), std::string::npos);
  EXPECT_NE(summary.find("\"explorer_changes\": []"), std::string::npos);
  EXPECT_EQ(summary, r.summary_json);
  const std::string manifest = slurp(b + "/run.manifest");
  EXPECT_NE(manifest.find("producer = \"explore\""), std::string::npos);
  for (const char* f : {"timeseries.csv", "summary.json", "scenario.resolved.toml", "run.h5"})
    EXPECT_NE(manifest.find(f), std::string::npos) << f;
  EXPECT_THROW(
      run::write_computed_run(p, *model, {}, sim.load_parts(), b, "explore", Json::object()),
      InputError);
  EXPECT_EQ(slurp(b + "/summary.json"), summary);  // the refused save left the folder as it was
}
