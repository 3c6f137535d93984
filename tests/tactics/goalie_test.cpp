// The goalie's decisions on a world model built from server messages.
#include "tactics/goalie.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/server_messages.h"
#include "world/world_model.h"

namespace parallax::tactics {
namespace {

using test::make_see;
using test::parse;
using test::sb;

TEST(GoalieClear, ABallHeMayNotCatchIsClearedInOneKickAtTheWing) {
  // The goalie with the ball just behind him at his goal, a teammate's back pass: no catch.
  // He clears it in one kick at the wing; the plan of up to three kicks started with a preparing
  // kick that moved the ball round him towards the goal line (a match: into our goal).
  const geom::Vec2 me(-50.0, 0.0), ball(-50.55, 0.2);
  world::WorldModel wm("Parallax");
  wm.on_message(parse("(init l 1 before_kick_off)"));
  wm.on_message(parse("(change_player_type l 1 goalie)"));
  wm.on_message(parse("(hear 1 referee play_on)"));
  for (int t = 1; t <= 3; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me, 0.0, ball)));
  }
  ASSERT_TRUE(wm.game().goalie());
  ASSERT_TRUE(wm.ball_kickable());
  GoalieMemory mem;
  mem.last_kicker = Kicker::kTeammate;
  std::vector<std::string> events;
  const auto c = goalie_play_on(wm, Situation{}, mem, events);
  ASSERT_TRUE(c);
  double power = 0, dir = 0;
  ASSERT_EQ(std::sscanf(c->text.c_str(), "(kick %lf %lf)", &power, &dir), 2) << c->text;
  // The wing (-15.5, 32) lies about 42 degrees left of his body (facing +x).
  const double wing = geom::dir_deg(geom::Vec2(-15.5, 32.0) - wm.ball().pos);
  EXPECT_NEAR(dir, wing, 10.0);
  EXPECT_NEAR(power, 100.0, 1e-6);
}

}  // namespace
}  // namespace parallax::tactics
