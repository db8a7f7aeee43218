// The recorded-run timeline: play/pause, speed limits, stop at the end, scrub and step on the
// frame grid.
#include "session/timeline.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace bs::ui {
namespace {

TEST(Timeline, PlaysAtSpeedAndStopsAtTheEnd) {
  Timeline tl(2.0, 0.1);
  EXPECT_EQ(tl.frames(), 21);
  EXPECT_FALSE(tl.playing());
  tl.advance(0.5);  // paused: nothing moves
  EXPECT_EQ(tl.time(), 0.0);
  tl.play();
  tl.set_speed(2.0);
  tl.advance(0.25);
  EXPECT_DOUBLE_EQ(tl.time(), 0.5);
  EXPECT_EQ(tl.frame(), 5);
  tl.advance(0.03);  // t = 0.56: still frame 5
  EXPECT_EQ(tl.frame(), 5);
  EXPECT_DOUBLE_EQ(tl.frame_time(), 0.5);
  tl.advance(10);
  EXPECT_EQ(tl.time(), 2.0);
  EXPECT_FALSE(tl.playing());
  EXPECT_EQ(tl.frame(), 20);
  tl.play();  // from the end: starts again
  EXPECT_EQ(tl.time(), 0.0);
  EXPECT_TRUE(tl.playing());
}

TEST(Timeline, SpeedIsClamped) {
  // The documented playback range of `explore --speed` and the panel: 0.1 to 10.
  Timeline tl(1.0, 0.1);
  tl.set_speed(100);
  EXPECT_EQ(tl.speed(), 10.0);
  tl.set_speed(0.001);
  EXPECT_EQ(tl.speed(), 0.1);
  tl.set_speed(-1);
  EXPECT_EQ(tl.speed(), 0.1);
  tl.set_speed(3.5);  // inside: kept
  EXPECT_EQ(tl.speed(), 3.5);
  tl.play();
  tl.advance(0.2);
  EXPECT_DOUBLE_EQ(tl.time(), 0.7);
}

TEST(Timeline, SeekSnapsToFramesAndStepPauses) {
  Timeline tl(3.0, 1.0 / 30);
  tl.seek(1.01);
  EXPECT_EQ(tl.frame(), 30);
  EXPECT_DOUBLE_EQ(tl.time(), 1.0);
  tl.seek(-5);
  EXPECT_EQ(tl.time(), 0.0);
  tl.seek(99);
  EXPECT_EQ(tl.time(), 3.0);
  EXPECT_EQ(tl.frame(), 90);
  tl.seek(2.0);
  tl.play();
  tl.step(-2);
  EXPECT_FALSE(tl.playing());
  EXPECT_EQ(tl.frame(), 58);
  tl.step(1000);  // clamped at the last frame
  EXPECT_EQ(tl.frame(), 90);
  tl.step(-1000);
  EXPECT_EQ(tl.frame(), 0);
}

TEST(Timeline, RejectsBadSpans) {
  EXPECT_THROW(Timeline(1.0, 0.0), InputError);
  EXPECT_THROW(Timeline(-1.0, 0.1), InputError);
  EXPECT_THROW(Timeline(NAN, 0.1), InputError);
}

}  // namespace
}  // namespace bs::ui
