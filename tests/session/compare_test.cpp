// The legend of runs compared side by side: exactly the keys that differ, output.* left out.
#include "session/compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace bs::ui {
namespace {

TEST(Compare, ListsTheKeysThatDiffer) {
  Scenario a, b, c;
  a.set("output.dir", std::string("runs/a"));
  b.set("output.dir", std::string("runs/b"));
  c.set("output.dir", std::string("runs/c"));
  EXPECT_TRUE(differing_keys({&a, &b}).empty());  // only output.dir differs
  b.set_real("pendulum.initial_angle", 1.6);
  c.set_real("waves.frequency_hz", 0.95);
  const auto keys = differing_keys({&a, &b, &c});
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_NE(std::find(keys.begin(), keys.end(), "pendulum.initial_angle"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "waves.frequency_hz"), keys.end());
  const auto text = describe(c, {"waves.frequency_hz"});
  ASSERT_EQ(text.size(), 1u);
  EXPECT_EQ(text[0], "waves.frequency_hz = 0.95");
  EXPECT_TRUE(differing_keys({&a}).empty());
}

}  // namespace
}  // namespace bs::ui
