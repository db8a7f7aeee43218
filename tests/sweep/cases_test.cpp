// Case generation (engine/sweep/cases): order, ids, scenarios, invalid values, perturbations.
#include "sweep/cases.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/errors.hpp"

using namespace bs::sweep;

namespace {

Sweep make(const std::string& body, const std::string& out = "OUT") {
  return Sweep(
      SweepSpec::load_string("base = \"../scenarios/default.toml\"\n" + body,
                             std::string(BUOYSCOPE_SOURCE_DIR) + "/assets/sweeps/test-inline.toml"),
      out);
}

const std::string kGrid =
    "[set]\n\"solver.duration\" = 2.0\n"
    "[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [0.8, 0.9]\n"
    "[[axis]]\nkey = \"pto.torque\"\nlinspace = [0.05, 0.17, 3]\n";

}  // namespace

TEST(SweepCases, GridOrderIdsAndScenarios) {
  const Sweep sw = make(kGrid);
  ASSERT_EQ(sw.cases().size(), 6u);
  EXPECT_EQ(sw.keys(), (std::vector<std::string>{"waves.frequency_hz", "pto.torque"}));
  const char* f[] = {"0.8", "0.8", "0.8", "0.9", "0.9", "0.9"};
  const char* T[] = {"0.05", "0.11", "0.17", "0.05", "0.11", "0.17"};
  for (size_t k = 0; k < 6; ++k) {
    const Case& c = sw.cases()[k];
    EXPECT_EQ(c.id, "c000" + std::to_string(k));
    EXPECT_EQ(c.values[0].text, f[k]);
    EXPECT_EQ(c.values[1].text, T[k]);
    EXPECT_TRUE(c.values[0].numeric);
    EXPECT_TRUE(c.error.empty());
    EXPECT_EQ(c.replica, -1);
    const bs::Scenario s = sw.scenario(c);
    EXPECT_EQ(s.real("waves.frequency_hz"), std::stod(f[k]));
    EXPECT_EQ(s.real("pto.torque"), std::stod(T[k]));
    EXPECT_EQ(s.real("solver.duration"), 2.0);
    EXPECT_EQ(s.text("output.dir"), "OUT/cases/" + c.id);
    EXPECT_EQ(sw.case_dir(c), "OUT/cases/" + c.id);
  }
  EXPECT_EQ(&sw.find("c0004"), &sw.cases()[4]);
  EXPECT_NE(bs::test::error_of([&] { sw.find("c0006"); }).find("cases c0000 to c0005"),
            std::string::npos);
}

TEST(SweepCases, ZipTakesAxesTogether) {
  const Sweep sw = make(
      "combine = \"zip\"\n"
      "[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [0.8, 0.9, 1.0]\n"
      "[[axis]]\nkey = \"hydro.model\"\nvalues = [\"none\", \"froude-krylov\", "
      "\"none\"]\n");
  ASSERT_EQ(sw.cases().size(), 3u);
  EXPECT_EQ(sw.cases()[1].values[0].text, "0.9");
  EXPECT_EQ(sw.cases()[1].values[1].text, "froude-krylov");
  EXPECT_FALSE(sw.cases()[1].values[1].numeric);
  EXPECT_EQ(sw.scenario(sw.cases()[2]).text("hydro.model"), "none");
}

TEST(SweepCases, InvalidValueMakesOnlyThatCaseInvalid) {
  const Sweep sw = make("[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [0.8, -1.0, 0.9]\n");
  ASSERT_EQ(sw.cases().size(), 3u);
  EXPECT_TRUE(sw.cases()[0].error.empty());
  EXPECT_TRUE(sw.cases()[2].error.empty());
  const std::string& e = sw.cases()[1].error;
  EXPECT_NE(e.find("test-inline.toml:2 [[axis]] waves.frequency_hz value 2"), std::string::npos)
      << e;
  EXPECT_NE(e.find("waves.frequency_hz = -1 is out of range; allowed"), std::string::npos) << e;
  EXPECT_EQ(sw.cases()[1].values[0].text, "-1");  // as written in the file (shortest form)
  EXPECT_EQ(bs::test::error_of([&] { sw.scenario(sw.cases()[1]); }), e);
  // A wrong type is an invalid case too, with the parameter's kind in the message.
  const Sweep t = make("[[axis]]\nkey = \"pto.type\"\nvalues = [\"linear\", 3]\n");
  EXPECT_TRUE(t.cases()[0].error.empty());
  EXPECT_NE(t.cases()[1].error.find("pto.type must be one of the listed strings"),
            std::string::npos)
      << t.cases()[1].error;
}

TEST(SweepCases, SetErrorsStopTheSweep) {
  EXPECT_NE(bs::test::error_of([] {
              make("[set]\n\"waves.amplitude\" = -1.0\n");
            }).find("test-inline.toml:3 [set]: waves.amplitude = -1 is out of range"),
            std::string::npos);
}

TEST(SweepCases, PerturbationsAreReproducibleAndDistributed) {
  const std::string p =
      "[[axis]]\nkey = \"waves.frequency_hz\"\nvalues = [0.8, 0.9]\n"
      "[[perturb]]\nkey = \"pendulum.initial_angle\"\nnormal = 0.05\nreplicas = 3\nseed = 7\n";
  const Sweep a = make(p), b = make(p);
  ASSERT_EQ(a.cases().size(), 6u);
  EXPECT_EQ(a.keys(), (std::vector<std::string>{"waves.frequency_hz", "pendulum.initial_angle"}));
  for (size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(a.cases()[k].replica, static_cast<int>(k % 3));
    EXPECT_EQ(a.cases()[k].values[1].text, b.cases()[k].values[1].text);
    // base 1.5 rad + the replica's offset, the same at both frequencies
    EXPECT_EQ(a.scenario(a.cases()[k]).real("pendulum.initial_angle"),
              1.5 + perturbation_offset(a.spec().perturb[0], static_cast<int>(k % 3)));
    EXPECT_EQ(a.cases()[k].values[1].text, a.cases()[k % 3].values[1].text);
  }
  EXPECT_NE(a.cases()[0].values[1].text, a.cases()[1].values[1].text);
  // Another seed, other offsets.
  Perturb q = a.spec().perturb[0];
  const double o7 = perturbation_offset(q, 0);
  q.seed = 8;
  EXPECT_NE(perturbation_offset(q, 0), o7);
  // Normal: mean 0 and standard deviation `width` (4000 replicas: 3-sigma bounds).
  q.width = 2.0;
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int r = 0; r < n; ++r) {
    const double x = perturbation_offset(q, r);
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 3 * 2.0 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 2.0, 3 * 2.0 / std::sqrt(2.0 * n));
  // Uniform: within +-width, variance width^2 / 3.
  q.distribution = Perturb::uniform;
  sum = sum2 = 0;
  for (int r = 0; r < n; ++r) {
    const double x = perturbation_offset(q, r);
    EXPECT_LE(std::abs(x), 2.0);
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 3 * 2.0 / std::sqrt(3.0 * n));
  EXPECT_NEAR(sum2 / n, 4.0 / 3.0, 0.1);
}

TEST(SweepCases, PerturbedValueOutOfRangeIsAnInvalidCase) {
  const Sweep sw = make(
      "[[perturb]]\nkey = \"waves.amplitude\"\nuniform = 1.0\nreplicas = 8\n"
      "seed = 3\n");
  int invalid = 0;
  for (const auto& c : sw.cases())
    if (!c.error.empty()) {
      ++invalid;
      EXPECT_NE(c.error.find("[[perturb]] waves.amplitude replica"), std::string::npos) << c.error;
    }
  EXPECT_GT(invalid, 0);  // 0.032 + U(-1, 1) < 0 in about half the replicas
  EXPECT_LT(invalid, 8);
}

TEST(SweepCases, DigestIsFnv1a) {
  EXPECT_EQ(digest(""), "cbf29ce484222325");
  EXPECT_EQ(digest("a"), "af63dc4c8601ec8c");
  EXPECT_NE(digest("a"), digest("b"));
}
