// Panel declarations: every bad declaration is rejected with a message naming the control and
// the rule; good ones convert display units exactly (rad <-> deg checked against 180/pi).
#include "session/panel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>

#include "common/errors.hpp"
#include "core/error.hpp"

using namespace bs;
using namespace bs::ui;

namespace {

ControlOptions range(double mn, double mx, double step = 0) {
  ControlOptions o;
  o.min = mn;
  o.max = mx;
  o.step = step;
  return o;
}

using bs::test::error_of;

}  // namespace

TEST(Panel, UnknownParameterSuggestsClosest) {
  Panel p;
  const std::string e = error_of([&] { p.slider("waves.frequncy_hz", range(0.1, 1)); });
  EXPECT_NE(e.find("unknown parameter"), std::string::npos) << e;
  EXPECT_NE(e.find("waves.frequency_hz"), std::string::npos) << e;
}

TEST(Panel, MinGreaterThanMax) {
  Panel p;
  const std::string e = error_of([&] { p.slider("pto.torque", range(0.5, 0.1)); });
  EXPECT_NE(e.find("min 0.5 is greater than max 0.1"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { p.slider("pto.torque", range(0.5, 0.5)); }), "");
}

TEST(Panel, RangeOutsideDeclaredRange) {
  Panel p;
  // waves.frequency_hz is declared on [0.01, 20] Hz.
  const std::string e = error_of([&] { p.slider("waves.frequency_hz", range(0.0, 3.0)); });
  EXPECT_NE(e.find("outside the parameter's declared range"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { p.slider("waves.frequency_hz", range(0.5, 25.0)); }), "");
  EXPECT_EQ(error_of([&] { p.slider("waves.frequency_hz", range(0.01, 20.0)); }), "");
}

TEST(Panel, WrongControlKindAndBadStep) {
  Panel p;
  EXPECT_NE(error_of([&] { p.slider("pendulum.enabled", range(0, 1)); }).find("checkbox"),
            std::string::npos);
  EXPECT_NE(error_of([&] { p.checkbox("pto.torque", {}); }), "");
  EXPECT_NE(error_of([&] { p.combo("pto.torque", {}); }), "");
  EXPECT_NE(error_of([&] { p.slider("pto.torque", range(0, 1, 2)); }).find("step"),
            std::string::npos);
  EXPECT_NE(error_of([&] { p.slider("pto.torque", range(0, 1, -0.1)); }), "");
  // Too wide a declared range needs explicit bounds.
  EXPECT_NE(error_of([&] { p.slider("pendulum.mass", {}); }).find("min= and max="),
            std::string::npos);
}

TEST(Panel, ComboChoicesAndDuplicates) {
  Panel p;
  ControlOptions o;
  o.choices = {"none", "bogus"};
  EXPECT_NE(error_of([&] { p.combo("hydro.model", o); }).find("'bogus'"), std::string::npos);
  o.choices = {"prescribed"};
  o.initial = std::string("none");
  EXPECT_NE(error_of([&] { p.combo("hydro.model", o); }).find("not one of"), std::string::npos);
  o.initial.reset();
  p.combo("hydro.model", o);
  EXPECT_NE(error_of([&] { p.combo("hydro.model", {}); }).find("already has a control"),
            std::string::npos);
}

TEST(Panel, UnitConversionAndInitialValue) {
  Panel p;
  p.section("Pendulum");
  ControlOptions o = range(-90, 90, 1);
  o.unit = "deg";
  o.initial = 45.0;
  const Control& c = p.slider("pendulum.initial_angle", o);
  ASSERT_TRUE(c.initial);
  EXPECT_NEAR(std::get<double>(*c.initial), std::numbers::pi / 4, 1e-15);
  EXPECT_EQ(c.section, "Pendulum");
  EXPECT_NEAR(std::get<double>(p.value_for("pendulum.initial_angle", 90.0)), std::numbers::pi / 2,
              1e-15);
  EXPECT_NE(error_of([&] { p.value_for("pendulum.initial_angle", 91.0); }).find("slider range"),
            std::string::npos);
  ControlOptions bad = range(0, 1);
  bad.unit = "furlong";
  EXPECT_NE(error_of([&] { p.slider("pto.torque", bad); }).find("cannot be converted"),
            std::string::npos);
  // Initial value outside the slider range.
  ControlOptions out = range(0, 1);
  out.initial = 2.0;
  EXPECT_NE(error_of([&] { p.slider("pto.damping", out); }), "");
}

TEST(Panel, DefaultPanelHasTheRequiredControls) {
  const Panel p = Panel::default_panel();
  for (const char* k : {"waves.frequency_hz", "pto.torque", "pendulum.initial_angle",
                        "waves.amplitude", "pendulum.mass", "hydro.model"})
    EXPECT_NE(p.find(k), nullptr) << k;
  EXPECT_EQ(p.find("hydro.model")->type, ControlType::Combo);
}

// The shipped panel script is the C++ default panel written out (default_panel_script()). When
// they differ, the test writes the expected script to build/test-output/panel_default.py.
TEST(Panel, ShippedDefaultPanelScriptIsTheDefaultPanel) {
  const std::string path = std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/scripts/panel_default.py";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path << ": cannot open";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string expected = default_panel_script();
  if (ss.str() != expected) {
    const std::string out = std::string(BUOYSCOPE_BINARY_DIR) + "/test-output/panel_default.py";
    std::filesystem::create_directories(std::filesystem::path(out).parent_path());
    std::ofstream(out, std::ios::binary) << expected;
    FAIL() << path
           << " differs from the C++ default panel (engine/session/panel.cpp); the generated "
           << "script is in " << out;
  }
}
