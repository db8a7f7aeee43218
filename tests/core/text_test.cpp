// The one edit distance and closest-name helper behind every "did you mean" (core/text.hpp).
#include "core/text.hpp"

#include <gtest/gtest.h>

using namespace bs;

TEST(Text, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("wave", "waves"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
}

TEST(Text, ClosestNameWithinTheLimitOrNothing) {
  const std::vector<std::string> c = {"--duration", "--out", "--help", "--dt"};
  EXPECT_EQ(closest_name("--durations", c, 2), "--duration");
  EXPECT_EQ(closest_name("--otu", c, 2), "--out");
  EXPECT_EQ(closest_name("--zzzzzzzz", c, 2), "");
  EXPECT_EQ(closest_name("--dur", c, 2), "--duration");  // a prefix counts as close
  EXPECT_EQ(closest_name("x", {}, 5), "");
}
