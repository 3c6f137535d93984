// The taker of our restart may kick again in the same sequence but, once he has dashed, must not
// touch the ball before another player does (rcssserver's free-kick fault: FreeKickRef).
#include <gtest/gtest.h>

#include <optional>
#include <random>

#include "physics/ball_model.h"
#include "rcss/sexp.h"
#include "support/server_messages.h"
#include "tactics/team_decision.h"
#include "world/world_model.h"

namespace parallax::tactics {
namespace {

using test::has;
using test::make_see;
using test::parse;
using test::sb;

// Where an on-ball decision's event ("onball ... to (x y) ...") aims, if it says.
std::optional<geom::Vec2> onball_target(const std::string& onball) {
  const auto at = onball.find(" to (");
  double x = 0, y = 0;
  if (at == std::string::npos || std::sscanf(onball.c_str() + at, " to (%lf %lf)", &x, &y) != 2) return std::nullopt;
  return geom::Vec2(x, y);
}

TEST(SetPlayTaker, NoTouchAfterADashUntilSomeoneElseTouches) {
  const geom::Vec2 me(10.0, -5.0);
  world::WorldModel wm("Parallax");
  wm.on_message(parse("(init l 7 before_kick_off)"));
  wm.on_message(parse("(hear 1 referee free_kick_l)"));
  TeamDecision decision(FormationSet::builtin());
  int t = 1;
  // Our free kick, the ball at his feet: after the wait he kicks.
  bool kicked = false;
  for (; t <= 40 && !kicked; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me, 0.0, me + geom::Vec2(0.6, 0.0))));
    const auto cmds = decision.decide(wm);
    wm.on_commands_sent(cmds);
    kicked = has(cmds, rcss::CommandKind::kKick);
  }
  ASSERT_TRUE(kicked);
  wm.on_message(parse("(hear " + std::to_string(t) + " referee play_on)"));
  // The ball a little behind him: he moves away (and so dashes) without going for it.
  bool dashed = false;
  for (int k = 0; k < 8 && !dashed; ++k, ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me, 0.0, me + geom::Vec2(-1.8, 0.0))));
    const auto cmds = decision.decide(wm);
    wm.on_commands_sent(cmds);
    dashed = has(cmds, rcss::CommandKind::kDash);
  }
  ASSERT_TRUE(dashed);
  // The ball rolls back to his feet: no kick, no tackle.
  wm.on_message(parse(sb(t)));
  wm.on_message(parse(make_see(t, me, 0.0, me + geom::Vec2(0.6, 0.0))));
  ASSERT_TRUE(wm.ball_kickable());
  const auto cmds = decision.decide(wm);
  EXPECT_FALSE(has(cmds, rcss::CommandKind::kKick));
  EXPECT_FALSE(has(cmds, rcss::CommandKind::kTackle));
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

// The goalie with the ball in reach inside our area in play_on catches it: being near the ball
// himself is no back pass (only a teammate's kick, or his own, is).
TEST(GoalieDecision, CatchesABallInReachInsideTheArea) {
  const geom::Vec2 me(-48.0, 2.0);
  world::WorldModel wm("Parallax");
  wm.game().set_goalie(true);
  wm.on_message(parse("(init l 1 play_on)"));
  TeamDecision decision(FormationSet::builtin());
  std::vector<rcss::Command> cmds;
  wm.on_message(parse(sb(1)));
  wm.on_message(parse(make_see(1, me, 0.0, me + geom::Vec2(0.8, 0.2))));
  cmds = decision.decide(wm);
  EXPECT_TRUE(has(cmds, rcss::CommandKind::kCatch)) << cmds.front().text;
  // The next cycles are within the catch ban: he does not try again (the ban starts with any try).
  wm.on_commands_sent(cmds);
  wm.on_message(parse(sb(2)));
  wm.on_message(parse(make_see(2, me, 0.0, me + geom::Vec2(0.8, 0.2))));
  EXPECT_FALSE(has(decision.decide(wm), rcss::CommandKind::kCatch));
}

// Our kick-in, whose kick the goalie never saw, then the ball in his reach: a catch would be a
// back pass (as in a measured match), so he does not catch. After their kick-in he does.
TEST(GoalieDecision, NoCatchAfterOurRestartKickUnseen) {
  for (const char* restart : {"kick_in_l", "kick_in_r"}) {
    const geom::Vec2 me(-48.0, 2.0);
    world::WorldModel wm("Parallax");
    wm.game().set_goalie(true);
    wm.on_message(parse(std::string("(init l 1 ") + restart + ")"));
    TeamDecision decision(FormationSet::builtin());
    wm.on_message(parse(sb(1)));
    wm.on_message(parse(make_see(1, me, 0.0, me + geom::Vec2(20.0, 25.0))));
    decision.decide(wm);
    wm.on_message(parse("(hear 2 referee play_on)"));
    wm.on_message(parse(sb(2)));
    wm.on_message(parse(make_see(2, me, 0.0, me + geom::Vec2(0.8, 0.2))));
    const auto cmds = decision.decide(wm);
    EXPECT_EQ(has(cmds, rcss::CommandKind::kCatch), std::string(restart) == "kick_in_r") << restart;
  }
}

// Just after a catch on the area's edge the goalie does not turn (the held ball would turn
// with him, out of the area: a catch fault); then he moves inside.
TEST(GoalieDecision, HoldsStillAfterACatchThenMovesInside) {
  const geom::Vec2 me(-36.3, 5.6);
  world::WorldModel wm("Parallax");
  wm.game().set_goalie(true);
  wm.on_message(parse("(init l 1 play_on)"));
  TeamDecision decision(FormationSet::builtin());
  wm.on_message(parse(sb(1)));
  wm.on_message(parse(make_see(1, me, 0.0, me + geom::Vec2(-0.3, 0.3))));
  decision.decide(wm);
  wm.on_message(parse("(hear 2 referee goalie_catch_ball_l)"));
  wm.on_message(parse("(hear 2 referee free_kick_l)"));
  std::vector<std::string> bodies;
  for (int t = 2; t <= 5; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me, 0.0, me + geom::Vec2(-0.3, 0.3))));
    const auto cmds = decision.decide(wm);
    ASSERT_FALSE(cmds.empty());
    bodies.push_back(cmds.front().text);
    wm.on_commands_sent(cmds);
  }
  EXPECT_EQ(bodies[0].rfind("(turn 0", 0), 0u) << bodies[0];
  bool moved = false;
  for (const auto& b : bodies) moved = moved || b.rfind("(move", 0) == 0;
  EXPECT_TRUE(moved) << bodies[1] << " " << bodies[2];
}

// The goalie at (-48, 2) in play_on, facing +x: the ball seen 15 m out, then a teammate's pass
// heard of (he did not see the kick) and the ball at `at` from him, `others` seen both cycles.
struct AfterHeardPass {
  std::vector<rcss::Command> cmds;
  std::vector<std::string> events;
  bool kickable = false;
};
AfterHeardPass goalie_after_heard_pass(const geom::Vec2& at, const std::vector<test::SeenPlayer>& others) {
  const geom::Vec2 me(-48.0, 2.0);
  world::WorldModel wm("Parallax");
  wm.game().set_goalie(true);
  wm.on_message(parse("(init l 1 play_on)"));
  TeamDecision decision(FormationSet::builtin());
  wm.on_message(parse(sb(1)));
  wm.on_message(parse(test::add_players(make_see(1, me, 0.0, me + geom::Vec2(15.0, 5.0)), me, 0.0, others)));
  decision.decide(wm);
  decision.take_events();
  wm.on_message(parse(sb(2)));
  wm.hear_pass(1);
  wm.on_message(parse(test::add_players(make_see(2, me, 0.0, me + at), me, 0.0, others)));
  AfterHeardPass r;
  r.kickable = wm.ball_kickable();
  r.cmds = decision.decide(wm);
  r.events = decision.take_events();
  return r;
}

// A teammate's pass the goalie only heard of: no catch.
TEST(GoalieDecision, NoCatchOfAHeardTeammatePass) {
  EXPECT_FALSE(has(goalie_after_heard_pass({0.8, 0.2}, {}).cmds, rcss::CommandKind::kCatch));
}

// Our defender's tackle off their attacker, said like a pass, with the attacker still beside the
// ball when it reaches the goalie: a teammate's kick (the back-pass rule counts tackles), no
// catch. Judged by who stood nearest, it had been the attacker's: 7 of 8 back passes in s17a.
TEST(GoalieDecision, NoCatchAfterATeammateSaysHisTackle) {
  const std::vector<test::SeenPlayer> attacker{{"Other", 9, {-46.4, 2.6}}};
  EXPECT_FALSE(has(goalie_after_heard_pass({0.8, 0.2}, attacker).cmds, rcss::CommandKind::kCatch));
}

// A teammate's pass at his feet in play (no catch: a back pass) with two of theirs on the way
// to the wing: the chain search's kick, to the free teammate on the other side, not the fixed
// one-kick clearance at the wing (it went to them 38 % of the time, s17a).
TEST(GoalieDecision, ABallHeMayNotCatchIsKickedByTheSearch) {
  const std::vector<test::SeenPlayer> seen{{"Parallax", 3, {-36.0, -14.0}},
                                           {"Other", 9, {-43.0, 9.0}},
                                           {"Other", 10, {-38.0, 14.0}}};
  const AfterHeardPass r = goalie_after_heard_pass({0.6, -0.2}, seen);
  ASSERT_TRUE(r.kickable);
  EXPECT_TRUE(has(r.cmds, rcss::CommandKind::kKick)) << r.cmds.front().text;
  std::string onball;
  for (const auto& e : r.events)
    if (e.find("onball") != std::string::npos) onball = e;
  ASSERT_FALSE(onball.empty()) << "no on-ball search";
  const auto target = onball_target(onball);
  ASSERT_TRUE(target) << onball;
  EXPECT_LT(target->y(), 0.0) << onball;  // away from their two men, not at the wing (y = +32)
}

// Our free kick just outside our area with the ball at the goalie's feet: the kick is the field
// player's who takes our restarts there (our no. 4, beside it), not the goalie's. His old fixed
// clearance at the wing fired for any ball at his feet outside play.
TEST(GoalieDecision, NoKickAtOurRestartOutsideTheArea) {
  const geom::Vec2 me(-34.5, 0.0);
  world::WorldModel wm("Parallax");
  wm.game().set_goalie(true);
  wm.on_message(parse("(init l 1 before_kick_off)"));
  wm.on_message(parse("(hear 1 referee free_kick_l)"));
  TeamDecision decision(FormationSet::builtin());
  const std::vector<test::SeenPlayer> others{{"Parallax", 4, {-33.0, 2.0}}, {"Other", 9, {-24.0, 4.0}}};
  std::vector<rcss::Command> cmds;
  for (int t = 1; t <= 8; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(test::add_players(make_see(t, me, 0.0, me + geom::Vec2(0.5, 0.2)), me, 0.0, others)));
    ASSERT_TRUE(wm.ball_kickable());
    cmds = decision.decide(wm);
    wm.on_commands_sent(cmds);
    EXPECT_FALSE(has(cmds, rcss::CommandKind::kKick)) << "cycle " << t << ": " << cmds.front().text;
  }
}

// Kicks of his goal kick from a ball at `offset` from him (he faces +x) until it leaves him;
// the ball's speed then.
double goal_kick(const geom::Vec2& offset, int* kicks, std::mt19937* rng) {
  const rcss::ServerParams sp;
  const rcss::PlayerType type = rcss::default_player_type(sp);
  physics::PlayerState me;
  me.pos = geom::Vec2(-46.6, -9.0);
  me.body = 0.0;
  physics::BallState ball;
  ball.pos = me.pos + offset;
  world::WorldModel wm("Parallax");
  wm.game().set_goalie(true);
  wm.on_message(parse("(init l 1 before_kick_off)"));
  wm.on_message(parse("(hear 1 referee goal_kick_l)"));
  TeamDecision decision(FormationSet::builtin());
  *kicks = 0;
  for (int t = 1; t <= 40; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me.pos, me.body, ball.pos)));
    const auto cmds = decision.decide(wm);
    wm.on_commands_sent(cmds);
    if (cmds.empty()) return 0.0;
    geom::Vec2 accel = geom::Vec2::Zero();
    const auto e = rcss::read_sexp(cmds.front().text);
    if (!e.value) return 0.0;
    auto arg = [&](std::size_t i) { return e.value->items.size() > i ? e.value->items[i].number().value_or(0.0) : 0.0; };
    if (e.value->head() == "kick") {
      ++*kicks;
      accel = physics::kick_accel(sp, type, me, ball, arg(1), arg(2));
      // The server's kick noise: a uniform direction, up to its radius.
      const double r = std::uniform_real_distribution<double>(0.0, physics::kick_max_rand(sp, type, me, ball, arg(1)))(*rng);
      accel += geom::polar(r, std::uniform_real_distribution<double>(-180.0, 180.0)(*rng));
    }
    if (e.value->head() == "dash") return 0.0;  // he must stay at the ball
    if (e.value->head() == "turn") me.body = geom::normalize_deg(me.body + arg(1));
    ball = physics::step_ball(sp, ball, accel);
    // The kick that sends it: the ball is out of his reach after it.
    if (geom::dist(ball.pos, me.pos) > type.kickable_area(sp)) return ball.vel.norm() / sp.ball_decay;
  }
  return 0.0;
}

// His goal kick from a ball round him takes several kicks: they are the ones he planned, not a
// new plan each cycle (which moved the ball round him 4 to 9 times in matches), and the ball
// leaves fast.
TEST(GoalieDecision, FinishesAGoalKickOfSeveralKicksAsPlanned) {
  std::mt19937 rng(7);
  for (double dir = -180.0; dir < 180.0; dir += 30.0) {
    for (double d : {0.5, 0.8, 1.0}) {
      int kicks = 0;
      const double speed = goal_kick(geom::polar(d, dir), &kicks, &rng);
      EXPECT_LE(kicks, 3) << dir << " " << d;
      EXPECT_GT(speed, 2.0) << dir << " " << d;
    }
  }
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

// A goal kick with our team in its goal-kick places and four of theirs pressing, one of them 16 m
// out on the line to the near wing, none of ours free of them by 4.5 m (free_receiver, before):
// his fixed choice was 3.0 m a cycle along that line, lost 67 % of the time at goal kicks (s18e
// and s18g); the on-ball search's kick goes where we get it.
TEST(GoalieDecision, AGoalKickIsTheSearchsKickAwayFromTheirMan) {
  const geom::Vec2 me(-47.5, -9.2);
  const geom::Vec2 ball(-47.0, -9.16);
  const std::vector<test::SeenPlayer> seen{
      {"Parallax", 2, {-33.0, -11.0}}, {"Parallax", 3, {-33.0, 11.0}}, {"Parallax", 4, {-27.0, -26.0}},
      {"Parallax", 5, {-27.0, 26.0}},  {"Parallax", 6, {-22.0, 0.0}},  {"Parallax", 7, {-10.0, -15.0}},
      {"Parallax", 8, {-10.0, 15.0}},  {"Other", 9, {-33.0, -16.5}},   {"Other", 10, {-31.0, -8.0}},
      {"Other", 11, {-31.0, 9.0}},     {"Other", 7, {-24.0, 3.0}}};
  world::WorldModel wm("Parallax");
  wm.game().set_goalie(true);
  wm.on_message(parse("(init l 1 before_kick_off)"));
  wm.on_message(parse("(hear 1 referee goal_kick_l)"));
  TeamDecision decision(FormationSet::builtin());
  std::string onball;
  for (int t = 1; t <= 40 && onball.empty(); ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(test::add_players(make_see(t, me, 0.0, ball), me, 0.0, seen)));
    const auto cmds = decision.decide(wm);
    wm.on_commands_sent(cmds);
    for (const auto& e : decision.take_events())
      if (e.find("onball") != std::string::npos) onball = e;
  }
  ASSERT_FALSE(onball.empty()) << "no on-ball search";
  const auto target = onball_target(onball);
  ASSERT_TRUE(target) << onball;
  // Not along the line to the wing past their no. 9 (y = -30 at x = -10).
  const double along_wing = -9.16 + (target->x() + 47.0) * (-30.0 + 9.16) / 37.0;
  EXPECT_GT(std::fabs(target->y() - along_wing), 4.0) << onball;
}

}  // namespace
}  // namespace parallax::tactics
