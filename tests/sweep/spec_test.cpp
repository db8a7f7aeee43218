// The sweep file (engine/sweep/spec): what it reads and every error naming the file, the line and
// the field.
#include "sweep/spec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/errors.hpp"

namespace fs = std::filesystem;
using bs::sweep::SweepSpec;
using bs::test::error_of;

namespace {

// A sweep file next to the shipped scenarios' folder, so that base = "../scenarios/..." works.
std::string spec_path() {
  return std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/sweeps/test-inline.toml";
}

SweepSpec parse(const std::string& text) {
  return SweepSpec::load_string(text, spec_path());
}

std::string error(const std::string& text) {
  return error_of([&] { parse(text); });
}

const std::string kBase = "base = \"../scenarios/default.toml\"\n";

}  // namespace

TEST(SweepSpec, ReadsTheIssueExample) {
  const SweepSpec s = parse(kBase +
                            "combine = \"grid\"\n"
                            "[set]\n"
                            "\"solver.duration\" = 20.0\n"
                            "[set.pto]\n"
                            "type = \"hysteresis\"\n"
                            "[[axis]]\n"
                            "key = \"waves.frequency_hz\"\n"
                            "values = [0.8, 0.9]\n"
                            "[[axis]]\n"
                            "key = \"pto.torque\"\n"
                            "linspace = [0.05, 0.17, 3]\n"
                            "[[perturb]]\n"
                            "key = \"pendulum.initial_angle\"\n"
                            "normal = 0.05\n"
                            "replicas = 5\n"
                            "seed = 1\n");
  EXPECT_EQ(fs::path(s.base), fs::path(BUOYSCOPE_SOURCE_DIR) / "assets/scenarios/default.toml");
  ASSERT_EQ(s.set.size(), 2u);  // (toml++ lists a table's keys in order)
  EXPECT_EQ(s.set[0].key, "pto.type");
  EXPECT_EQ(s.set[0].value, "'hysteresis'");
  EXPECT_EQ(s.set[0].line, 6);
  EXPECT_EQ(s.set[1].key, "solver.duration");
  EXPECT_EQ(s.set[1].value, "20");
  EXPECT_EQ(s.set[1].line, 4);
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"0.8", "0.9"}));
  EXPECT_EQ(s.axes[1].values, (std::vector<std::string>{"0.05", "0.11", "0.17"}));
  EXPECT_EQ(s.axes[1].line, 10);
  ASSERT_EQ(s.perturb.size(), 1u);
  EXPECT_EQ(s.perturb[0].distribution, bs::sweep::Perturb::normal);
  EXPECT_DOUBLE_EQ(s.perturb[0].width, 0.05);
  EXPECT_EQ(s.replicas(), 5);
  EXPECT_EQ(s.points(), 6u);
  EXPECT_EQ(s.case_count(), 30u);
}

TEST(SweepSpec, LinspaceLogspaceAndZip) {
  const SweepSpec s = parse(kBase +
                            "combine = \"zip\"\n"
                            "[[axis]]\nkey = \"waves.frequency_hz\"\nlinspace = [0.65, 1.0, 8]\n"
                            "[[axis]]\nkey = \"pto.damping\"\nlogspace = [0.001, 10, 8]\n");
  // Inner points rounded to 15 digits: 0.7, not 0.7000000000000001; the ends exact.
  EXPECT_EQ(s.axes[0].values,
            (std::vector<std::string>{"0.65", "0.7", "0.75", "0.8", "0.85", "0.9", "0.95", "1"}));
  ASSERT_EQ(s.axes[1].values.size(), 8u);
  EXPECT_EQ(s.axes[1].values.front(), "0.001");
  EXPECT_EQ(s.axes[1].values.back(), "10");
  for (size_t i = 1; i < 8; ++i)  // geometric: a constant ratio 10^(4/7)
    EXPECT_NEAR(std::stod(s.axes[1].values[i]) / std::stod(s.axes[1].values[i - 1]),
                std::pow(10.0, 4.0 / 7.0), 1e-12);
  EXPECT_EQ(s.points(), 8u);
  EXPECT_EQ(
      parse(kBase + "[[axis]]\nkey = \"pto.torque\"\nlinspace = [0.1, 0.2, 1]\n").axes[0].values,
      (std::vector<std::string>{"0.1"}));
}

TEST(SweepSpec, ErrorsNameFileLineAndField) {
  const std::string p = spec_path();
  EXPECT_EQ(error("combine = \"grid\"\n"),
            p + ": needs base = \"SCENARIO.toml\" (relative to the sweep file)");
  EXPECT_NE(error("base = \"nope.toml\"\n").find(p + ":1: base = \"nope.toml\": no such scenario"),
            std::string::npos);
  EXPECT_NE(error(kBase + "combin = \"grid\"\n").find(p + ":2: sweep file: unknown field 'combin'"),
            std::string::npos);
  EXPECT_NE(error(kBase + "combine = \"cross\"\n").find(":2: combine = \"cross\": allowed"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[axis]]\nkey = \"waves.frequncy_hz\"\nvalues = [1]\n")
                .find(p + ":3: [[axis]] key: unknown parameter 'waves.frequncy_hz' (did you mean "
                          "'waves.frequency_hz'?)"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[axis]]\nkey = \"pto.torque\"\nvalues = [1]\nlinspace = [0, 1, 2]\n")
                .find(":2: [[axis]] pto.torque: give exactly one of values, linspace, logspace"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[axis]]\nkey = \"pto.torque\"\nlinspace = [0, 1, 0]\n")
                .find(":4: linspace count = 0 is out of range"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[axis]]\nkey = \"pto.torque\"\nlinspace = [0, 1]\n")
                .find(":4: linspace must be [start, stop, count]"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[axis]]\nkey = \"pto.torque\"\nlogspace = [0, 1, 3]\n")
                .find(":4: logspace needs start and stop > 0"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[axis]]\nkey = \"pto.torque\"\nvalues = []\n")
                .find(":4: [[axis]] pto.torque: values must be a non-empty array"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[axis]\nkey = \"pto.torque\"\n").find("[[axis]] tables"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[axis]]\nkey = \"pto.torque\"\nvalue = [1]\n")
                .find(":4: [[axis]]: unknown field 'value'; allowed: key, linspace, logspace, "
                      "values"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[axis]]\nkey = \"output.dir\"\nvalues = [\"a\"]\n")
                .find("output.dir is set by the sweep"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[axis]]\nkey = \"pto.torque\"\nvalues = [1]\n"
                          "[[axis]]\nkey = \"pto.torque\"\nvalues = [2]\n")
                .find(":5: [[axis]] pto.torque is already an axis"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[set]\n\"pto.torque\" = 0.1\n[[axis]]\nkey = \"pto.torque\"\n"
                          "values = [1]\n")
                .find(":3: [set] pto.torque is also an axis"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[set]\n\"pto.torqe\" = 0.1\n").find(":3: [set]: unknown parameter"),
            std::string::npos);
  EXPECT_NE(error(kBase + "combine = \"zip\"\n[[axis]]\nkey = \"pto.torque\"\nvalues = [1, 2]\n"
                          "[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [1]\n")
                .find(":6: combine = \"zip\" needs axes of one length: waves.frequency_hz has 1, "
                      "pto.torque has 2"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[perturb]]\nkey = \"pto.type\"\nnormal = 1\nreplicas = 2\nseed = 1\n")
                .find(":3: [[perturb]] pto.type: only real parameters can be perturbed"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[perturb]]\nkey = \"pto.torque\"\nnormal = 1\nreplicas = 2\n")
                .find(":2: [[perturb]] pto.torque: needs seed = N"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[perturb]]\nkey = \"pto.torque\"\nnormal = 1\nuniform = 1\n"
                          "replicas = 2\nseed = 1\n")
                .find("give one of normal = SD or uniform = HALF_WIDTH"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[perturb]]\nkey = \"pto.torque\"\nnormal = -1\nreplicas = 2\n"
                          "seed = 1\n")
                .find(":4: [[perturb]] normal must be >= 0"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[perturb]]\nkey = \"pto.torque\"\nnormal = 1\nreplicas = 2\nseed = 1\n"
                          "[[perturb]]\nkey = \"pto.damping\"\nnormal = 1\nreplicas = 3\n"
                          "seed = 1\n")
                .find(":7: [[perturb]] pto.damping: replicas = 3 differs from 2"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[[axis]]\nkey = 3\n").find(":3: [[axis]] key must be a string"),
            std::string::npos);
  EXPECT_NE(error(kBase + "[set\n").find(p + ":2: TOML syntax error"), std::string::npos);
  EXPECT_NE(error_of([] {
              SweepSpec::load_file("/nonexistent/s.toml");
            }).find("/nonexistent/s.toml: cannot open sweep file"),
            std::string::npos);
}
