// Save recording (ui/save_run): the explorer's live run written as a run folder. Its summary.json
// lists the live changes (explorer_changes) as valid JSON whatever the values hold: a choice
// changed live arrives in TOML quotes ("linear"), and the folder's name may hold quotes,
// backslashes, newlines and UTF-8.
#include "explorer/save_run.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "common/files.hpp"
#include "common/json_check.hpp"

using namespace bs;
using namespace bs::ui;

TEST(SaveRun, LiveChangeOfAChoiceWritesValidJson) {
  Scenario p =
      Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
  Session s(p);
  s.run_on_worker(1.0);
  s.advance_to(0.5);
  ASSERT_EQ(s.set("pto.type", std::string("linear")), Apply::Live);
  ASSERT_EQ(s.set("pto.damping", 0.05), Apply::Live);
  s.advance_to(1.0);
  const std::string dir = test::fresh_tmpdir("save_run_live_change") + "/" + test::kAwkwardText;
  save_live_run(s, dir);
  const auto summary = test::expect_json_file(dir + "/summary.json");
  ASSERT_TRUE(summary.contains("explorer_changes")) << test::slurp(dir + "/summary.json");
  const auto& changes = summary["explorer_changes"];
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0]["key"], "pto.type");
  EXPECT_EQ(changes[0]["value"], "\"linear\"");  // as the scenario file writes it
  EXPECT_EQ(changes[0]["t"], s.changes()[0].t);
  EXPECT_EQ(changes[1]["key"], "pto.damping");
  EXPECT_EQ(summary["window_ends"], "interpolated");
  EXPECT_EQ(test::expect_json_files(dir), 1);
}

// A session's own summary (`sim.summary()` in Python) and the summary.json of Save recording
// of the same run agree: the same window ends (interpolated from the recorded samples in both, by
// the one interpolation of every sample field), the same window means of every load part and the
// same tracer drift. (They differed: the two interpolations had different fields.)
TEST(SaveRun, SavedRecordingHasTheSessionsSummary) {
  Scenario p =
      Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/default.toml");
  p.apply_override("markers.count=3");
  Session s(p);
  s.run_on_worker(0.2);  // the worker computes up to 0.2 s past the display
  s.advance_to(12.0);
  // Let it reach 12.2 s (a time of both the frame and the sample grid), then save: the saved run
  // ends there, and the session is then shown there.
  for (int i = 0; i < 3000 && s.live()->computed() < 12.2 - 1e-9; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  const std::string dir = test::fresh_tmpdir("save_run_summary") + "/run";
  save_live_run(s, dir);
  const auto saved = test::expect_json_file(dir + "/summary.json");
  ASSERT_NEAR(saved["load_means"]["window_t1_s"].get<double>(), 12.2, 1e-9);
  s.advance_to(12.2);
  ASSERT_NEAR(s.time(), 12.2, 1e-9);
  const auto live = nlohmann::ordered_json::parse(s.summary_json());
  ASSERT_TRUE(live.contains("load_means") && saved.contains("load_means"));
  EXPECT_EQ(saved["load_means"], live["load_means"]);
  ASSERT_TRUE(live.contains("tracer_drift_m_s"));
  EXPECT_EQ(saved["tracer_drift_m_s"], live["tracer_drift_m_s"]);
  EXPECT_EQ(saved["window_ends"], live["window_ends"]);
  EXPECT_EQ(saved["mean_power_w"], live["mean_power_w"]);
}
