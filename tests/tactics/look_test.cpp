// The on-ball scan turns the head to the stalest players, within the neck's range.
#include "tactics/look.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parallax::tactics {
namespace {

TEST(Look, HeadGoesToTheStalestPlayers) {
  // Body facing +x. Fresh players ahead, two unseen for 15 cycles on the left (+y, 70 degrees
  // off the body): the head turns left far enough to have them in the cone.
  const Vec2 me(0, 0);
  std::vector<Seen> players{{Vec2(10, 0), 0}, {Vec2(12, 2), 1}, {Vec2(4, 11), 15}, {Vec2(3, 9), 15}};
  const double neck = scan_neck_angle(me, 0.0, players, 45.0);
  EXPECT_GT(neck, 25.0);
  EXPECT_LE(neck, 90.0);
  for (const auto& p : {players[2], players[3]})
    EXPECT_LE(std::fabs(geom::angle_diff_deg(geom::dir_deg(p.pos - me), neck)), 45.0);
}

TEST(Look, StaysWithinTheNeckRangeAndPrefersAhead) {
  // Equally stale players ahead-right (-63 degrees) and behind-left (101 degrees), too far apart
  // for one look: the head stays in [-90, 90] of the body and picks the one towards their goal.
  const Vec2 me(0, 0);
  std::vector<Seen> players{{Vec2(5, -10), 10}, {Vec2(-2, 10), 10}};
  const double neck = scan_neck_angle(me, 0.0, players, 45.0);
  EXPECT_LE(std::fabs(neck), 90.0);
  EXPECT_LT(neck, 0.0);
  // Nothing stale at all: no turn.
  EXPECT_EQ(scan_neck_angle(me, 0.0, {{Vec2(10, 0), 0}}, 45.0), 0.0);
}

}  // namespace
}  // namespace parallax::tactics
