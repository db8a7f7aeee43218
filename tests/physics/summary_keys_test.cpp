// The summary table (physics/summary_keys.hpp): every key a summary holds is in it, in table
// order; each key's name ends with its unit; a "*" key is found and described with the load
// part's name; a stopped run's summary has only its own keys; the text values of a summary
// (a stopped run's error) round-trip through its JSON whatever they hold.
#include "physics/summary_keys.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <map>

#include "common/json_check.hpp"
#include "common/run_analysis.hpp"
#include "core/json.hpp"

using namespace bs;

namespace {

std::shared_ptr<const Model> model_of(const std::string& file,
                                      const std::vector<std::string>& sets) {
  Scenario p = Scenario::load_file(std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scenarios/" + file);
  for (const auto& s : sets) p.apply_override(s);
  return std::make_shared<const Model>(Model::build(p, file));
}

// The scalar keys of a summary as summary.json's readers name them: nested objects joined with
// '.', array elements as key[i].
void leaf_keys(const Json& v, const std::string& key, std::vector<std::string>& out) {
  if (v.is_object()) {
    for (const auto& [k, m] : v.items()) leaf_keys(m, key.empty() ? k : key + "." + k, out);
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      leaf_keys(v[i], key + "[" + std::to_string(i) + "]", out);
  } else {
    out.push_back(key);
  }
}

// Every key is in the table, and the table entries they name come in table order.
void expect_in_table_order(const Json& summary) {
  std::vector<std::string> keys;
  leaf_keys(summary, "", keys);
  ASSERT_FALSE(keys.empty());
  std::map<const SummaryKey*, std::size_t> index;
  for (std::size_t i = 0; i < summary_keys().size(); ++i) index[&summary_keys()[i]] = i;
  std::size_t last = 0;
  std::string last_part;
  for (const auto& k : keys) {
    const SummaryKey* e = find_summary_key(k);
    ASSERT_NE(e, nullptr) << k;
    EXPECT_EQ(summary_description(k).rfind("summary.json: ", 0), std::string::npos) << k;
    // The "*" keys repeat per load part; every other key follows the one before it.
    const std::string part = k.rfind("load_means.parts.", 0) == 0 ? k.substr(0, k.rfind('.')) : "";
    if (part.empty() || part == last_part) {
      EXPECT_GE(index[e], last) << k;
    }
    last = index[e];
    last_part = part;
  }
}

}  // namespace

TEST(SummaryKeys, EveryKeyOfASummaryIsInTheTableInItsOrder) {
  const auto regular = model_of("default.toml", {"solver.duration=3"});
  const RunAnalysis a = test::run_and_analyse(regular);
  ASSERT_FALSE(a.mean_load_parts().empty());
  expect_in_table_order(a.summary());
  EXPECT_TRUE(a.summary().contains("load_means"));
  const auto irregular = model_of("default.toml", {"solver.duration=3", "waves.type=\"jonswap\"",
                                                   "waves.components=8", "markers.count=2"});
  const RunAnalysis b = test::run_and_analyse(irregular);
  const Json s = b.summary();
  expect_in_table_order(s);
  for (const char* k : {"sea_state", "tracer_drift_m_s"}) EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_TRUE(s["pitch_rao_rad_per_rad"].is_null());  // a single-frequency quantity
  EXPECT_EQ(std::prev(s.end()).key(), "provenance");
  // Without window ends: no load means.
  RunAnalysis c(*regular, regular->duration);
  c.set_load_parts({{"drag", true, ""}});
  EXPECT_FALSE(c.summary().contains("load_means"));
}

TEST(SummaryKeys, StoppedRunHasItsOwnKeysAndKeepsItsText) {
  const auto m = model_of("default.toml", {"solver.duration=3"});
  const RunAnalysis a = test::run_and_analyse(m);
  const RunStop stop{"partial", test::kAwkwardText, 1.25, 26, 1.25};
  const Json s = a.summary(&stop);
  std::vector<std::string> top;
  for (const auto& [k, v] : s.items()) top.push_back(k);
  EXPECT_EQ(
      top, (std::vector<std::string>{"status", "stopped_at_s", "error", "hydro_model", "duration_s",
                                     "samples", "last_sample_s", "provenance"}));
  expect_in_table_order(s);
  const Json back = Json::parse(a.json(&stop));
  EXPECT_EQ(back, s);
  EXPECT_EQ(back["error"], test::kAwkwardText);
  EXPECT_EQ(back["samples"], 26);
}

TEST(SummaryKeys, NameEndsWithItsUnit) {
  // The naming rule of summary.json's keys (longest suffix first); the cos-2s exponent s and
  // the keys without a unit are the exceptions the table spells out.
  const std::pair<const char*, const char*> suffix[] = {{"_rad_per_rad", "rad/rad"},
                                                        {"_m_per_m", "m/m"},
                                                        {"_w_m", "W/m"},
                                                        {"_m_s", "m/s"},
                                                        {"_hz", "Hz"},
                                                        {"_rad", "rad"},
                                                        {"_w", "W"},
                                                        {"_j", "J"},
                                                        {"_m", "m"},
                                                        {"_n", "N"},
                                                        {"_s", "s"}};
  for (const auto& k : summary_keys()) {
    const std::string key = k.key;
    std::string want;
    for (const auto& [tail, unit] : suffix)
      if (key.size() > std::strlen(tail) &&
          key.compare(key.size() - std::strlen(tail), std::strlen(tail), tail) == 0) {
        want = unit;
        break;
      }
    if (key == "sea_state.spreading_s") want = "";
    EXPECT_EQ(k.unit, want) << key;
    EXPECT_NE(std::string(k.description), "") << key;
  }
}

TEST(SummaryKeys, FindsArrayElementsAndLoadParts) {
  EXPECT_EQ(summary_unit("initial_position_m[2]"), "m");
  EXPECT_EQ(summary_unit("load_means.parts.drag.x_n"), "N");
  EXPECT_EQ(summary_unit("load_means.parts.drag.applied"), "");
  EXPECT_EQ(summary_description("load_means.parts.velocity_squared.along_waves_n"),
            "window mean of the velocity_squared force along the waves");
  EXPECT_EQ(summary_description("load_means.parts.drag.y_n"),
            "window mean of the drag force, inertial y");
  EXPECT_EQ(find_summary_key("load_means.parts.a.b.x_n"), nullptr);  // a part name has no '.'
  EXPECT_EQ(find_summary_key("no_such_key_w"), nullptr);
  EXPECT_EQ(summary_unit("no_such_key_w"), "");
  EXPECT_EQ(summary_description("no_such_key_w"), "summary.json: no_such_key_w");
}
