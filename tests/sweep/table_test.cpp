// The sweep table (engine/sweep/table): columns, units, CSV text of done, failed and pending
// cases; and the summary reader it uses (engine/run/summary).
#include "sweep/table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.hpp"
#include "core/quote.hpp"
#include "physics/summary_keys.hpp"
#include "run/summary.hpp"

using namespace bs::sweep;

namespace {

Sweep make() {
  return Sweep(SweepSpec::load_string(
                   "base = \"../scenarios/default.toml\"\n"
                   "[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [0.8, 0.9, 1.0]\n"
                   "[[perturb]]\nkey = \"pendulum.initial_angle\"\nuniform = 0.1\nreplicas = 1\n"
                   "seed = 2\n",
                   std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/sweeps/t.toml"),
               "OUT");
}

}  // namespace

TEST(SweepTable, ColumnsRowsAndCsv) {
  const Sweep sw = make();
  std::vector<CaseRecord> rs(3);
  rs[0] = {"c0000", Status::done, 0, "",
           "{\n  \"hydro_model\": \"froude-krylov\",\n  \"window\": {\"t0_s\": 30, "
           "\"wave_periods\": 27},\n"
           "  \"mean_power_w\": 0.0123456789,\n  \"drift_speed_m_s\": null\n}\n"};
  rs[1] = {"c0001", Status::failed, 3, "at t = 2 s: diverged, \"badly\"\nsecond line", ""};
  rs[2] = {"c0002", Status::pending, 0, "", ""};
  const Table t = make_table(sw, rs);
  std::vector<std::string> names;
  for (const auto& c : t.columns) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"case", "status", "waves.frequency_hz",
                                             "pendulum.initial_angle", "replica", "hydro_model",
                                             "window.t0_s", "window.wave_periods", "mean_power_w",
                                             "drift_speed_m_s", "error"}));
  EXPECT_EQ(t.columns[2].units, "Hz");
  EXPECT_EQ(t.columns[3].units, "rad");
  EXPECT_TRUE(t.columns[2].numeric);
  EXPECT_FALSE(t.columns[5].numeric);
  EXPECT_EQ(t.columns[6].units, "s");
  EXPECT_EQ(t.columns[8].units, "W");
  EXPECT_EQ(t.columns[9].units, "m/s");
  EXPECT_EQ(t.columns[8].number[0], 0.0123456789);
  EXPECT_TRUE(std::isnan(t.columns[8].number[1]));
  EXPECT_TRUE(std::isnan(t.columns[9].number[0]));  // null in summary.json
  const std::string angle = sw.cases()[0].values[1].text;
  const std::string csv = table_csv(t);
  const std::string head =
      "case,status,waves.frequency_hz,pendulum.initial_angle,replica,hydro_model,window.t0_s,"
      "window.wave_periods,mean_power_w,drift_speed_m_s,error\n";
  EXPECT_EQ(csv.substr(0, head.size()), head);
  EXPECT_NE(csv.find("c0000,done,0.8," + angle + ",0,froude-krylov,30,27,0.0123456789,,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("c0001,failed,0.9," + sw.cases()[1].values[1].text +
                     ",0,,,,,,\"at t = 2 s: diverged, \"\"badly\"\"\nsecond line\"\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("c0002,pending,1,"), std::string::npos) << csv;
}

TEST(RunSummary, ScalarsUnitsAndErrors) {
  const auto v = bs::run::json_scalars(
      "{\"a_w\": -1.5e-3, \"s\": \"x\\\"y\\u00e9\", \"o\": {\"t_s\": 2, \"in\": {\"b\": true}}, "
      "\"n\": null}",
      "t.json");
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0].key, "a_w");
  EXPECT_EQ(v[0].text, "-0.0015");  // as the program writes the number (core/json.hpp)
  EXPECT_EQ(v[0].number, -1.5e-3);
  EXPECT_EQ(v[1].text, "x\"y\xc3\xa9");
  EXPECT_EQ(v[2].key, "o.t_s");
  EXPECT_EQ(v[3].key, "o.in.b");
  EXPECT_EQ(v[3].kind, bs::run::JsonScalar::Bool);
  EXPECT_EQ(v[4].kind, bs::run::JsonScalar::Null);
  const auto arr = bs::run::json_scalars("{\"p_m\": [1, 2.5]}", "t.json");
  ASSERT_EQ(arr.size(), 2u);
  EXPECT_EQ(arr[1].key, "p_m[1]");
  EXPECT_EQ(arr[1].number, 2.5);
  EXPECT_EQ(bs::summary_unit("initial_position_m[1]"), "m");
  EXPECT_NE(bs::test::error_of([] {
              bs::run::json_scalars("{\"a\": [[1]]}", "t.json");
            }).find("t.json: not a valid summary (nested arrays are not read"),
            std::string::npos);
  EXPECT_NE(bs::test::error_of([] { bs::run::json_scalars("{\"a\": 1", "t.json"); }).find("t.json"),
            std::string::npos);
  using bs::summary_unit;
  EXPECT_EQ(summary_unit("mean_power_w"), "W");
  EXPECT_EQ(summary_unit("drift_speed_m_s"), "m/s");
  EXPECT_EQ(summary_unit("wave_power_per_metre_w_m"), "W/m");
  EXPECT_EQ(summary_unit("pitch_rao_rad_per_rad"), "rad/rad");
  EXPECT_EQ(summary_unit("heave_rao_m_per_m"), "m/m");
  EXPECT_EQ(summary_unit("encounter_frequency_hz"), "Hz");
  EXPECT_EQ(summary_unit("energy_balance.balance_error_j"), "J");
  EXPECT_EQ(summary_unit("hull_diameter_m"), "m");
  EXPECT_EQ(summary_unit("window.t0_s"), "s");
  EXPECT_EQ(summary_unit("capture_width_ratio"), "");
  EXPECT_EQ(summary_unit("window.wave_periods"), "");
  EXPECT_EQ(summary_unit("load_means.parts.drag.x_n"), "N");
  EXPECT_EQ(summary_unit("load_means.parts.drag.applied"), "");
  EXPECT_EQ(summary_unit("sea_state.te_s"), "s");
  EXPECT_EQ(summary_unit("sea_state.spreading_s"), "");  // the cos-2s exponent, not seconds
  EXPECT_EQ(bs::summary_description("sea_state.spreading_s").rfind("summary.json", 0),
            std::string::npos);
  EXPECT_EQ(bs::quote_string("a\"b\\\n\x01"), "\"a\\\"b\\\\\\n\\u0001\"");
}
