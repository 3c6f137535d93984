// Aiming a tackle by the ball race in constructed scenes: a tackle goes to a free teammate rather
// than straight on into the opponents, never into our own goal, and a touch into our goal is
// scored as a goal against.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/ball_model.h"
#include "support/server_messages.h"
#include "support/race_scene.h"
#include "tactics/field_value.h"
#include "tactics/tackle.h"
#include "tactics/team_decision.h"
#include "world/world_model.h"

namespace parallax::tactics {
namespace {

physics::PlayerState state_of(const RacePlayer& p) {
  physics::PlayerState s;
  s.pos = p.pos;
  s.body = p.body.value_or(0.0);
  return s;
}

physics::BallState ball_at(const Vec2& pos) {
  physics::BallState b;
  b.pos = pos;
  return b;
}

// Where a ball from `pos` at `vel` crosses x = -52.5 (nullopt: it stops first).
std::optional<double> crossing_our_goal_line(Vec2 pos, Vec2 vel) {
  for (int t = 0; t < 200 && vel.norm() > 0.01; ++t) {
    const Vec2 next = pos + vel;
    if (next.x() < -52.5) return pos.y() + (next.y() - pos.y()) * (-52.5 - pos.x()) / (next.x() - pos.x());
    pos = next;
    vel *= kSp.ball_decay;
  }
  return std::nullopt;
}

TEST(Tackle, GoesToTheFreeTeammateNotStraightIntoThem) {
  // We face their goal with the ball 0.8 m in front; the holder, just beyond it, dribbles
  // towards us, and more opponents are ahead and on our right. A teammate is free ahead on our
  // left.
  Scene s(Vec2(-30, 0), 0.0);
  const Vec2 ball(-29.2, 0);
  s.opp(Vec2(-28.6, 0), 9);
  s.field.players.back().body = 180.0;
  s.opp(Vec2(-22, -2.5), 10);
  s.opp(Vec2(-24, -9), 11);
  s.opp(Vec2(-15, -3), 7);
  const int mate = s.mate(Vec2(-17, 9), 6);
  const auto me = state_of(s.field.players[0]);
  const TackleAim aim = aim_tackle(s.field, 0, me, ball_at(ball), 0.2);
  EXPECT_EQ(aim.outcome.next_holder, mate);
  EXPECT_GT(aim.outcome.chance, 0.5);
  EXPECT_GT(aim.vel.y(), 0.5);
  // Straight ahead, the strongest tackle, would have given it to them.
  HolderState h;
  h.holder = 0;
  h.ball = ball;
  const Vec2 ahead = physics::tackle_accel(kSp, me, ball_at(ball), 0.0);
  const OnBallAction straight = evaluate_touch(s.field, h, OnBallKind::kSpace, ahead, -1);
  EXPECT_LT(straight.chance, 0.3);
  EXPECT_GT(aim.outcome.value, straight.value + 10.0);
}

TEST(Tackle, NeverIntoOurOwnGoal) {
  // Running back towards our goal, body to it, the ball in front of us near the goal mouth: the
  // strongest tackle (straight ahead) would score for them.
  for (double y : {-3.0, 0.0, 2.5}) {
    Scene s(Vec2(-49.0, y), 180.0);
    const Vec2 ball(-49.8, y);
    s.opp(Vec2(-50.2, y + 0.4), 9);
    s.opp(Vec2(-46, y - 4), 10);
    s.opp(Vec2(-44, y + 6), 11);
    const auto me = state_of(s.field.players[0]);
    const TackleAim aim = aim_tackle(s.field, 0, me, ball_at(ball), 0.2);
    const auto cross = crossing_our_goal_line(ball, aim.vel);
    if (cross) {
      EXPECT_GT(std::fabs(*cross), kSp.goal_width * 0.5) << y;
    }
    EXPECT_GT(aim.outcome.value, -FieldValue::kGoal) << y;
  }
}

TEST(Tackle, ATouchIntoOurGoalIsAGoalAgainst) {
  Scene s(Vec2(-48, 0), 180.0);
  s.opp(Vec2(-40, 10), 9);
  HolderState h;
  h.holder = 0;
  h.ball = Vec2(-48.8, 0);
  const OnBallAction into = evaluate_touch(s.field, h, OnBallKind::kSpace, Vec2(-2.0, 0.0), -1);
  EXPECT_EQ(into.value, -FieldValue::kGoal);
  // Wide of the post: their corner kick, bad but not a goal.
  const OnBallAction wide = evaluate_touch(s.field, h, OnBallKind::kSpace, Vec2(-1.0, 2.5), -1);
  EXPECT_GT(wide.value, -FieldValue::kGoal + 50.0);
}

// The decision tackles a holder at the ball in front of us, but not while our last tackle still
// freezes us (the server would ignore it).
TEST(Tackle, NotWhileTheLastOneStillFreezesUs) {
  const Vec2 me(-30, 0), ball(-28.7, 0);  // 1.3 m in front: not kickable, tackled at 0.08
  auto tackles = [&](int expires) {
    world::WorldModel wm("Parallax");
    wm.on_message(test::parse("(init l 4 before_kick_off)"));
    wm.on_message(test::parse("(hear 0 referee play_on)"));
    TeamDecision decision(FormationSet::builtin());
    std::string body = test::sb(1);
    const std::string from = "(tackle (expires 0)";
    body.replace(body.find(from), from.size(), "(tackle (expires " + std::to_string(expires) + ")");
    wm.on_message(test::parse(body));
    wm.on_message(test::parse(test::add_players(test::make_see(1, me, 0.0, ball), me, 0.0,
                                                {{"HELIOS", 9, ball + Vec2(0.6, 0.0)}})));
    for (const auto& c : decision.decide(wm))
      if (c.kind == rcss::CommandKind::kTackle) return true;
    return false;
  };
  EXPECT_TRUE(tackles(0));
  EXPECT_FALSE(tackles(6));
}


TEST(Tackle, DeflectsOnlyTheirPassGoingByInOurHalf) {
  const Vec2 ours(-45, 3), theirs(10, 3);
  EXPECT_TRUE(deflect_pass(0.1, ours, 2.0, true));
  EXPECT_FALSE(deflect_pass(0.1, ours, 2.0, false));             // we get there first: intercept it
  EXPECT_FALSE(deflect_pass(kDeflectMaxFail + 0.05, ours, 2.0, true));  // too likely to freeze us for nothing
  EXPECT_FALSE(deflect_pass(0.1, ours, 0.2, true));             // a ball at rest is run at, not tackled
  EXPECT_FALSE(deflect_pass(0.1, theirs, 2.0, true));           // their half: keep our shape
}

// A cross flies across our box 1.4 m in front of our defender, out of his kickable area; their
// forward 6 m on gets it first. He tackles it away. With that forward far off (we get to the ball
// first) he goes for it instead.
TEST(Tackle, TacklesTheirCrossGoingByButNotABallWeWin) {
  const Vec2 me(-44, 0), ball(-42.6, -0.3);  // fail 0.12
  const Vec2 vel(0.0, 2.2);  // across our box, in front of him
  auto tackles = [&](const Vec2& forward) {
    world::WorldModel wm("Parallax");
    wm.on_message(test::parse("(init l 3 before_kick_off)"));
    wm.on_message(test::parse("(hear 0 referee play_on)"));
    TeamDecision decision(FormationSet::builtin());
    wm.on_message(test::parse(test::sb(1)));
    // The ball with its distance and direction changes, as the server prints them for an
    // observer at rest.
    std::string see = test::add_players(test::make_see(1, me, 0.0, ball), me, 0.0, {{"HELIOS", 9, forward}});
    const Vec2 r = ball - me;
    const double d = r.norm();
    const Vec2 e = r / d;
    char entry[96];
    const std::string head = "((b) ";
    const std::size_t at = see.find(head);
    const std::size_t end = see.find(')', at + head.size());
    std::snprintf(entry, sizeof entry, "%s %.2f %.1f", see.substr(at + head.size(), end - at - head.size()).c_str(),
                  vel.dot(e), (e.x() * vel.y() - e.y() * vel.x()) / d * 180.0 / M_PI);
    see.replace(at + head.size(), end - at - head.size(), entry);
    wm.on_message(test::parse(see));
    EXPECT_FALSE(wm.ball_kickable());
    EXPECT_GT(wm.ball().vel.norm(), 1.5);
    for (const auto& c : decision.decide(wm))
      if (c.kind == rcss::CommandKind::kTackle) return true;
    return false;
  };
  EXPECT_TRUE(tackles(Vec2(-42.5, 7.0)));
  EXPECT_FALSE(tackles(Vec2(-20.0, 25.0)));
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

// rcssserver Referee::checkFoul: the charge needs an opponent on the ball between tackler and
// ball, within both players' sizes of the line, his body turned away from us (within 90 degrees
// of the tackler-to-ball direction).
TEST(TackleFoul, ThroughHisBackIsChargedBesideOrInFrontOfHimNot) {
  const Vec2 me(-45.0, 0.0), ball(-43.0, 0.0);
  const double kick = 1.085, sizes = 0.6, margin = 0.3;
  // He stands between us and the ball, running away from us (body 0, as the line): a foul risk.
  EXPECT_TRUE(tackle_may_be_charged(me, ball, {-43.8, 0.1}, 0.0, kick, sizes, margin));
  // His body unknown: the worst case.
  EXPECT_TRUE(tackle_may_be_charged(me, ball, {-43.8, 0.1}, std::nullopt, kick, sizes, margin));
  // Facing us (body 180): no charge.
  EXPECT_FALSE(tackle_may_be_charged(me, ball, {-43.8, 0.1}, 180.0, kick, sizes, margin));
  // Beside the line by more than the sizes: no charge.
  EXPECT_FALSE(tackle_may_be_charged(me, ball, {-43.5, 1.2}, 0.0, kick, sizes, margin));
  // Beyond the ball: no charge.
  EXPECT_FALSE(tackle_may_be_charged(me, ball, {-42.3, 0.0}, 0.0, kick, sizes, margin));
  // Not at the ball (beyond his kickable area): no charge.
  EXPECT_FALSE(tackle_may_be_charged({-48.0, 0.0}, ball, {-45.0, 0.1}, 0.0, kick, sizes, margin));
}

}  // namespace
}  // namespace parallax::tactics
