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

// Our goalie in play_on at `me` with the head at `head` (global), having seen `ball` for three
// cycles.
world::WorldModel goalie_seeing(const geom::Vec2& me, double head, const geom::Vec2& ball) {
  world::WorldModel wm("Parallax");
  wm.on_message(parse("(init l 1 before_kick_off)"));
  wm.on_message(parse("(change_player_type l 1 goalie)"));
  wm.on_message(parse("(hear 1 referee play_on)"));
  for (int t = 1; t <= 3; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me, head, ball)));
  }
  return wm;
}

TEST(GoalieCatchRace, APassAcrossTheGoalMouthInFrontOfHimIsHisByHand) {
  // After a match (i0, cycle 1166): a pass from the by-line at y = 12.6 across our goal mouth at
  // 2.5 m a cycle went 3 m in front of the goalie to an opponent who shot. Here it passes 2.5 m
  // in front of him: with the kickable area he never gets it, with his catch radius in 3 cycles.
  const rcss::ServerParams sp;
  const rcss::PlayerType type = rcss::default_player_type(sp);
  physics::PlayerState me;
  me.pos = Vec2(-51.2, 6.2);
  me.body = -90.0;  // facing across the goal, the way the ball goes
  const auto path = physics::ball_path(sp, physics::BallState{Vec2(-49.6, 12.6), Vec2(0.28, -2.5)}, 30);
  const auto kick = physics::intercept(sp, type, me, path, physics::InterceptOptions{}, 0.0);
  CatchSituation cs;
  cs.play_on = true;
  cs.last_kicker = Kicker::kOpponent;
  const auto hands = catch_intercept(sp, type, me, path, cs);
  ASSERT_GE(hands.cycles, 0);
  EXPECT_TRUE(kick.cycles < 0 || hands.cycles < kick.cycles) << kick.cycles << " " << hands.cycles;
  EXPECT_LE(hands.cycles, 4);
  EXPECT_TRUE(ball_in_our_penalty_area(sp, hands.ball_pos));
  EXPECT_LE(geom::dist(hands.ball_pos, me.pos), 5.0);
  // A teammate's pass (a back pass): no race by hand.
  cs.last_kicker = Kicker::kTeammate;
  EXPECT_LT(catch_intercept(sp, type, me, path, cs).cycles, 0);
  // Out of the area (the same pass 20 m upfield): none either.
  cs.last_kicker = Kicker::kOpponent;
  const auto far = physics::ball_path(sp, physics::BallState{Vec2(-29.6, 12.6), Vec2(0.28, -2.5)}, 30);
  physics::PlayerState upfield = me;
  upfield.pos = Vec2(-31.8, 6.2);
  EXPECT_LT(catch_intercept(sp, type, upfield, far, cs).cycles, 0);
}

TEST(GoalieGuard, FacesAcrossTheGoalTheWayFromWhichHeSeesTheBall) {
  // He faces +y across the goal (head +90) and has just chosen that way; the ball is 42 degrees
  // to the right of straight out, 132 degrees from his body: no neck brings it into his narrow
  // view. He chooses to face -y, even within the hold on turning round.
  const geom::Vec2 me(-50.0, 3.0), ball(-40.0, -6.0);
  const world::WorldModel wm = goalie_seeing(me, 90.0, ball);
  ASSERT_NEAR(wm.self().body, 90.0, 2.0);
  GoalieMemory mem;
  mem.guard_body = 90.0;
  mem.guard_turned = wm.game().cycles_sensed();
  const rcss::Command c = goalie_guard(wm, mem, std::nullopt);
  EXPECT_EQ(mem.guard_body, -90.0);
  // And he turns round now, before he moves to the spot (moving on as he faced, he had lost
  // such a ball for several cycles).
  EXPECT_EQ(c.kind, rcss::CommandKind::kTurn) << c.text;
  // With the ball where facing +y sees it (30 degrees left of straight out), he keeps facing +y.
  const world::WorldModel wm2 = goalie_seeing(me, 90.0, geom::Vec2(-40.0, 9.0));
  GoalieMemory mem2;
  mem2.guard_body = 90.0;
  mem2.guard_turned = wm2.game().cycles_sensed();
  goalie_guard(wm2, mem2, std::nullopt);
  EXPECT_EQ(mem2.guard_body, 90.0);
}

TEST(GoalieCatchRace, ByHandHeGoesWhenHeIsThereNoLaterThanThey) {
  // A pass across the goal mouth he reaches by hand in 3 cycles, their forward at the far post
  // in 3: he goes (waiting for a lead of two cycles, he had let such passes by to a tap-in).
  EXPECT_TRUE(goalie_goes_first(3, 3, -1, false, true));
  EXPECT_FALSE(goalie_goes_first(3, 2, -1, false, true));
  // With his feet only he still wants two cycles on them before he leaves his spot.
  EXPECT_FALSE(goalie_goes_first(3, 3, -1, false, false));
  EXPECT_FALSE(goalie_goes_first(3, 4, -1, false, false));
  EXPECT_TRUE(goalie_goes_first(3, 5, -1, false, false));
  EXPECT_TRUE(goalie_goes_first(3, 3, -1, true, false));
  // A teammate there sooner takes it; nobody of theirs on the way: his.
  EXPECT_FALSE(goalie_goes_first(3, 9, 2, false, true));
  EXPECT_TRUE(goalie_goes_first(3, -1, -1, false, false));
  EXPECT_FALSE(goalie_goes_first(-1, -1, -1, false, true));
}

TEST(GoalieGuard, PlaysAgainstWhereTheyWillShootFrom) {
  const Vec2 ball(-38.0, -10.0), vel(-0.6, 0.5);
  Situation s;
  EXPECT_FALSE(guard_against(s, ball, vel));  // not theirs: the ball as it is
  s.they_win_ball = true;
  s.holder = ball;
  s.their_cycles = 0;  // a dribbler at it: where it rolls to next
  ASSERT_TRUE(guard_against(s, ball, vel));
  EXPECT_NEAR((*guard_against(s, ball, vel) - (ball + vel)).norm(), 0.0, 1e-9);
  s.holder = Vec2(-36.0, 4.0);  // a pass's receiver there in 6 cycles: where he gets it
  s.their_cycles = 6;
  EXPECT_NEAR((*guard_against(s, ball, vel) - *s.holder).norm(), 0.0, 1e-9);
}

TEST(GoalieCatchRace, ABallBehindHisBackWithinTheRadiusIsNotHisByHand) {
  // He faces +y across the goal; the ball is 0.9 m from him on his back side (towards -y), within
  // the catch radius but not the catch area (catch directions +-90 degrees of the body).
  const rcss::ServerParams sp;
  const rcss::PlayerType type = rcss::default_player_type(sp);
  physics::PlayerState me;
  me.pos = Vec2(-48.6, 2.8);
  me.body = 97.0;
  CatchSituation cs;
  cs.play_on = true;
  cs.last_kicker = Kicker::kOpponent;
  const auto behind = physics::ball_path(sp, physics::BallState{Vec2(-48.5, 1.9), Vec2(-2.0, -1.5)}, 20);
  const auto r = catch_intercept(sp, type, me, behind, cs);
  EXPECT_NE(r.cycles, 0);
  // The same ball in front of him (on his +y side) is his at once.
  const auto front = physics::ball_path(sp, physics::BallState{Vec2(-48.5, 3.7), Vec2(-2.0, 1.5)}, 20);
  EXPECT_EQ(catch_intercept(sp, type, me, front, cs).cycles, 0);
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

TEST(BallToucher, OurTackleOffTheirAttackerIsOurKick) {
  // A HELIOS attacker and our defender at the ball: the defender seen tackling with the ball
  // leaving him is the last kicker (a catch now is a back pass: 16 of 22 called on us); the
  // attacker seen kicking it, with our man not tackling, is; nothing seen either way is both.
  const Vec2 ball(-46.0, -14.0);
  const Vec2 away(-1.2, 1.2);  // towards our goal, away from both
  NearBall defender{Vec2(-45.5, -14.6), 0, false, true};
  NearBall attacker{Vec2(-45.3, -14.2), 0, false, false};
  const double reach = 1.3;
  EXPECT_EQ(ball_toucher_of(ball, away, reach, {defender}, {attacker}), Kicker::kTeammate);
  attacker.kicking = true;
  EXPECT_EQ(ball_toucher_of(ball, away, reach, {defender}, {attacker}), Kicker::kBoth);
  defender.tackling = false;
  EXPECT_EQ(ball_toucher_of(ball, away, reach, {defender}, {attacker}), Kicker::kOpponent);
  attacker.kicking = false;
  EXPECT_EQ(ball_toucher_of(ball, away, reach, {defender}, {attacker}), Kicker::kBoth);
  // A tackler the ball is not leaving (frozen beside a dribble) did not just touch it.
  defender.tackling = true;
  EXPECT_EQ(ball_toucher_of(ball, Vec2(0.2, 0.0), reach, {defender}, {attacker}), Kicker::kBoth);
  // Alone at the ball, either is the toucher; nobody near, nobody.
  EXPECT_EQ(ball_toucher_of(ball, away, reach, {defender}, {}), Kicker::kTeammate);
  EXPECT_EQ(ball_toucher_of(ball, away, reach, {}, {attacker}), Kicker::kOpponent);
  EXPECT_EQ(ball_toucher_of(Vec2(-30.0, 0.0), away, reach, {defender}, {attacker}), Kicker::kNone);
}

}  // namespace
}  // namespace parallax::tactics
