// Unit tests for engine/core/params: loading, validation messages, overrides, resolved round trip.
#include "core/params.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "common/errors.hpp"
#include "core/error.hpp"

using namespace bs;

using bs::test::error_of;

TEST(Params, DefaultsForEveryKey) {
  Scenario p;
  EXPECT_DOUBLE_EQ(p.real("waves.frequency_hz"), 0.9);
  EXPECT_EQ(p.text("pto.type"), "hysteresis");
  EXPECT_TRUE(std::isinf(p.real("environment.depth")));
  // Every key of the table: an empty scenario holds its declared default, marked default; the
  // default has the kind's type and lies in its range or among its choices; written in TOML
  // (Scenario::format_value) and loaded back it is the same value, now from the file.
  const auto& all = ParamTable::global().all();
  ASSERT_GT(all.size(), 50u);
  for (const ParamSpec& s : all) {
    SCOPED_TRACE(s.key);
    EXPECT_TRUE(p.is_default(s.key));
    EXPECT_EQ(p.value(s.key), s.def);
    EXPECT_FALSE(s.help.empty());
    auto in_range = [&](double v) { return v >= s.min && v <= s.max; };
    switch (s.kind) {
      case ParamKind::Real:
        EXPECT_TRUE(in_range(std::get<double>(s.def)));
        break;
      case ParamKind::Int:
        EXPECT_TRUE(in_range(static_cast<double>(std::get<std::int64_t>(s.def))));
        break;
      case ParamKind::Depth: {
        const double d = std::get<double>(s.def);
        EXPECT_TRUE(std::isinf(d) || in_range(d));
        break;
      }
      case ParamKind::Vec:
        EXPECT_EQ(std::get<std::vector<double>>(s.def).size(), static_cast<size_t>(s.length));
        for (double v : std::get<std::vector<double>>(s.def)) EXPECT_TRUE(in_range(v));
        break;
      case ParamKind::Choice: {
        const std::string& c = std::get<std::string>(s.def);
        EXPECT_NE(std::find(s.choices.begin(), s.choices.end(), c), s.choices.end()) << c;
        break;
      }
      default:
        break;
    }
    const std::string text =
        "[" + s.section() + "]\n" + s.name() + " = " + Scenario::format_value(s, s.def) + "\n";
    const Scenario back = Scenario::load_string(text, "one.toml");
    EXPECT_EQ(back.value(s.key), s.def) << text;
    EXPECT_EQ(back.origin(s.key), "one.toml:2") << text;
  }
}

TEST(Params, LoadsValuesAndNestedSections) {
  auto p = Scenario::load_string(
      "[waves]\nfrequency_hz = 1\namplitude = 0.05\n"
      "[environment]\ndepth = 3.5\n[hull]\ncg = [0, 0, -0.04]\n",
      "t.toml");
  EXPECT_DOUBLE_EQ(p.real("waves.frequency_hz"), 1.0);  // integer accepted for a real
  EXPECT_DOUBLE_EQ(p.real("environment.depth"), 3.5);
  EXPECT_DOUBLE_EQ(p.vec("hull.cg")[2], -0.04);
  EXPECT_EQ(p.origin("waves.amplitude"), "t.toml:3");
}

TEST(Params, UnknownKeySuggestsClosest) {
  auto msg = error_of([] { Scenario::load_string("[waves]\nfrequncy_hz = 1\n", "bad.toml"); });
  EXPECT_NE(msg.find("bad.toml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'waves.frequency_hz'"), std::string::npos) << msg;
  msg = error_of([] { Scenario::load_string("[wavez]\nfrequency_hz = 1\n", "bad.toml"); });
  EXPECT_NE(msg.find("unknown section [wavez]"), std::string::npos) << msg;
}

TEST(Params, OutOfRangeNamesRange) {
  auto msg = error_of([] { Scenario::load_string("[waves]\nfrequency_hz = 50\n", "r.toml"); });
  EXPECT_NE(msg.find("r.toml:2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("waves.frequency_hz"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[0.01, 20] Hz"), std::string::npos) << msg;
}

TEST(Params, WrongTypeAndBadChoice) {
  auto msg = error_of([] { Scenario::load_string("[waves]\namplitude = \"big\"\n", "w.toml"); });
  EXPECT_NE(msg.find("must be a number"), std::string::npos) << msg;
  msg = error_of([] { Scenario::load_string("[pto]\ntype = \"magic\"\n", "w.toml"); });
  EXPECT_NE(msg.find("\"hysteresis\", \"linear\", \"none\""), std::string::npos) << msg;
  msg = error_of([] { Scenario::load_string("[hull]\ncg = [1, 2]\n", "w.toml"); });
  EXPECT_NE(msg.find("hull.cg"), std::string::npos) << msg;
  msg = error_of([] { Scenario::load_string("[waves\n", "syntax.toml"); });
  EXPECT_NE(msg.find("syntax.toml:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("TOML syntax error"), std::string::npos) << msg;
}

TEST(Params, OverridesUseTomlSyntax) {
  Scenario p;
  p.apply_override("waves.amplitude=0.05");
  p.apply_override("hull.shape=\"mesh\"");
  p.apply_override("pto.type=linear");  // bare word for a string parameter
  p.apply_override("environment.depth=\"infinite\"");
  p.apply_override("hull.cg=[0, 0, -0.03]");
  EXPECT_DOUBLE_EQ(p.real("waves.amplitude"), 0.05);
  EXPECT_EQ(p.text("hull.shape"), "mesh");
  EXPECT_EQ(p.text("pto.type"), "linear");
  EXPECT_DOUBLE_EQ(p.vec("hull.cg")[2], -0.03);
  EXPECT_NE(error_of([&] { p.apply_override("waves.amplitude=-1"); }).find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of([&] { p.apply_override("waves.amplitud=1"); }).find("did you mean"),
            std::string::npos);
  EXPECT_NE(error_of([&] { p.apply_override("waves.amplitude"); }).find("section.key=value"),
            std::string::npos);
  EXPECT_NE(error_of([&] { p.apply_override("waves.amplitude=abc"); }).find("not valid TOML"),
            std::string::npos);
}

TEST(Params, ResolvedFileRoundTripsExactly) {
  Scenario p;
  p.apply_override("waves.frequency_hz=0.7123456789012345");
  p.apply_override("environment.depth=12.25");
  p.apply_override("hull.inertia=[[1,0,0],[0,2,0],[0,0,2.5]]");
  Scenario q = Scenario::load_string(p.to_toml(), "resolved");
  for (const auto& s : p.table().all())
    EXPECT_EQ(Scenario::format_value(s, p.value(s.key)), Scenario::format_value(s, q.value(s.key)))
        << s.key;
  EXPECT_EQ(p.real("waves.frequency_hz"), q.real("waves.frequency_hz"));
}

// The values-only form (what a sweep case's scenario digest is taken of): no comment, the same
// values read back, and a value change shows in it where a help text never can.
TEST(Params, ValuesOnlyFormHasNoCommentsAndRoundTrips) {
  Scenario p;
  p.apply_override("waves.frequency_hz=0.85");
  const std::string v = p.to_toml(false);
  EXPECT_EQ(v.find('#'), std::string::npos);
  EXPECT_NE(p.to_toml().find('#'), std::string::npos);
  Scenario q = Scenario::load_string(v, "values");
  for (const auto& s : p.table().all())
    EXPECT_EQ(Scenario::format_value(s, p.value(s.key)), Scenario::format_value(s, q.value(s.key)))
        << s.key;
  EXPECT_EQ(q.to_toml(false), v);
  q.apply_override("waves.frequency_hz=0.8500001");
  EXPECT_NE(q.to_toml(false), v);
}
