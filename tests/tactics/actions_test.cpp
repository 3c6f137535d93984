// kick_to within a number of kicks: the last kick of a planned sequence goes at the target.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/server_messages.h"
#include "tactics/actions.h"
#include "world/world_model.h"

namespace parallax::tactics {
namespace {

using test::make_see;
using test::parse;
using test::sb;

// The (kick POWER DIR) command's numbers.
bool kick_numbers(const rcss::Command& c, double& power, double& dir) {
  return c.kind == rcss::CommandKind::kKick && std::sscanf(c.text.c_str(), "(kick %lf %lf)", &power, &dir) == 2;
}

TEST(KickTo, WithOneKickLeftKicksAtTheTargetInsteadOfPreparing) {
  // The ball just behind him, the target far ahead at full speed: no single kick gets there, so
  // the plan of up to three kicks starts with a softer kick that a second one finishes; the
  // last kick of a sequence (one kick left) goes straight at the target, as fast as one kick can.
  const geom::Vec2 me(0.0, 0.0);
  world::WorldModel wm("Parallax");
  wm.on_message(parse("(init l 7 before_kick_off)"));
  wm.on_message(parse("(hear 1 referee play_on)"));
  for (int t = 1; t <= 3; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me, 0.0, me + geom::Vec2(-0.55, 0.1))));
  }
  ASSERT_TRUE(wm.ball_kickable());
  const Vec2 target(30.0, 0.0);
  double p3 = 0, d3 = 0, p1 = 0, d1 = 0;
  ASSERT_TRUE(kick_numbers(kick_to(wm, target, 3.0), p3, d3));
  ASSERT_TRUE(kick_numbers(kick_to(wm, target, 3.0, 1), p1, d1));
  EXPECT_LT(p3, 90.0);             // preparing: a softer kick that a second one finishes
  EXPECT_LT(std::fabs(d1), 10.0);  // at the target
  EXPECT_NEAR(p1, 100.0, 1e-6);    // as fast as one kick goes
}

}  // namespace
}  // namespace parallax::tactics
