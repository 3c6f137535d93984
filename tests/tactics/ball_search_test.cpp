// The lost-ball sweep: whatever the see timing, the sees come with the head at alternate ends of
// the neck's range, so a wide view covers the whole circle in two sees.
#include "tactics/ball_search.h"

#include <gtest/gtest.h>

#include <vector>

namespace parallax::tactics {
namespace {

// Plays `cycles` cycles with a see every `see_every` cycles (from cycle `first_see`) and returns
// the neck each see came with. A neck sent at cycle c holds from cycle c + 1 on.
std::vector<double> necks_seen(int see_every, int first_see, int cycles, int prefer = 1) {
  BallSearch search;
  std::vector<double> seen;
  double in_effect = 0.0;
  long last_see = -100;
  for (long c = 0; c < cycles; ++c) {
    if (c >= first_see && (c - first_see) % see_every == 0) {
      seen.push_back(in_effect);
      last_see = c;
    }
    in_effect = search.neck(c, last_see, -90.0, 90.0, prefer);
  }
  return seen;
}

TEST(BallSearch, EverySeeComesWithTheOtherHalfCircle) {
  for (int every : {1, 2, 3})
    for (int first = 0; first < every; ++first) {
      const auto seen = necks_seen(every, first, 40);
      ASSERT_GE(seen.size(), 10u);
      // The first see may come before the neck is at an end; after it, alternate ends.
      for (std::size_t i = 2; i < seen.size(); ++i) {
        EXPECT_EQ(std::abs(seen[i]), 90.0) << every << " " << first << " " << i;
        EXPECT_EQ(seen[i], -seen[i - 1]) << every << " " << first << " " << i;
      }
    }
}

TEST(BallSearch, AWideViewCoversTheCircleWithinTwoSeesOfTheStart) {
  // The wide view every third cycle: by the third see both ends have been seen (a ball behind
  // the body is in one of them), i.e. within 9 cycles of the start.
  for (int first = 0; first < 3; ++first) {
    const auto seen = necks_seen(3, first, 9);
    bool left = false, right = false;
    for (double n : seen) left |= n == 90.0, right |= n == -90.0;
    EXPECT_TRUE(left && right) << first;
  }
}

TEST(BallSearch, StartsOnTheSideWhereTheBallIsBelieved) {
  BallSearch s;
  EXPECT_EQ(s.neck(10, 5, -90, 90, -1), -90.0);
  BallSearch t;
  EXPECT_EQ(t.neck(10, 5, -90, 90, 1), 90.0);
  // A pause of more than a cycle starts a new search.
  EXPECT_EQ(t.neck(11, 11, -90, 90, 1), -90.0);
  EXPECT_EQ(t.neck(20, 11, -90, 90, 1), 90.0);
}

}  // namespace
}  // namespace parallax::tactics
