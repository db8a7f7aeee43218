// Save recording (ui/save_run): the explorer's live run written as a run folder. Its summary.json
// lists the live changes (explorer_changes) as valid JSON whatever the values hold: a choice
// changed live arrives in TOML quotes ("linear"), and the folder's name may hold quotes,
// backslashes, newlines and UTF-8.
#include "explorer/save_run.hpp"

#include <gtest/gtest.h>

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
