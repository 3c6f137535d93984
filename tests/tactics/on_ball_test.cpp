// The on-ball search in constructed situations: the ball race against hand-stepped balls, passes
// to open and covered teammates, an opponent's uncertainty region, shots at an open and a
// guarded goal, dribbles away from a near opponent, and a chain that finds pass-then-shot.
#include <gtest/gtest.h>

#include <cmath>

#include "tactics/ball_race.h"
#include "tactics/chain_search.h"
#include "tactics/field_value.h"
#include "tactics/on_ball.h"
#include "tactics/on_ball_actions.h"
#include "support/race_scene.h"

namespace parallax::tactics {
namespace {

// The search with no time limit: its result must not depend on how busy the machine is (under
// a batch of matches the 2.5 ms budget cut a chain short and a test failed).
ChainOptions unhurried() {
  ChainOptions o;
  o.time_budget_ms = 1e6;
  return o;
}

TEST(RunProfile, MatchesFullDashesStepByStep) {
  double v = 0.0, p = 0.0;
  for (int k = 1; k <= 20; ++k) {
    v = std::min(v + 100.0 * kType.dash_power_rate * kType.effort_max, kType.player_speed_max);
    p += v;
    v *= kType.player_decay;
    EXPECT_NEAR(kRun.dist(k), p, 1e-9) << k;
  }
  EXPECT_EQ(kRun.dist(0), 0.0);
  EXPECT_GT(kRun.dist(80), kRun.dist(60));
}

TEST(BallRace, BallPathAndFirstArrivalsFollowTheServerStep) {
  Scene s(Vec2(0, 0));
  const int m = s.mate(Vec2(15, 0), 9);
  const int o = s.opp(Vec2(15, 12), 4);
  RaceOptions ro;
  ro.skip = 0;
  const Vec2 vel(2.0, 0.0);
  const RaceResult r = race(s.field, Vec2(0.5, 0), vel, ro);
  ASSERT_EQ(r.mate, m);
  // The ball after t steps: 0.5 + 2 (1 - 0.94^t) / 0.06; the teammate standing on the line needs
  // it within his kickable area plus what he runs meanwhile (one turn: his body is unknown).
  auto ball_x = [](int t) { return 0.5 + 2.0 * (1.0 - std::pow(kSp.ball_decay, t)) / (1.0 - kSp.ball_decay); };
  const int t = r.mate_cycle;
  EXPECT_NEAR(r.mate_ball.x(), ball_x(t), 1e-9);
  EXPECT_LE(15.0 - ball_x(t) - kType.kickable_area(kSp), kRun.dist(t - 1) + 1e-9);
  EXPECT_GT(15.0 - ball_x(t - 1) - kType.kickable_area(kSp), kRun.dist(t - 2));
  EXPECT_TRUE(r.opp < 0 || r.opp_cycle > r.mate_cycle);
  (void)o;
}

TEST(BallRace, ABallLeavesThePitchTheCycleItIsBeyondALine) {
  // Towards the touch line at 1 m a cycle from y = 30: 33.65 after four steps, 34.43 after five
  // (the line and the ball's radius: 34.085). Along the pitch it stops 16.7 m on, inside.
  EXPECT_EQ(cycles_to_leave(kSp, Vec2(0, 30), Vec2(0, 1.0)), 5);
  EXPECT_EQ(cycles_to_leave(kSp, Vec2(0, -30), Vec2(0, -1.0)), 5);
  EXPECT_EQ(cycles_to_leave(kSp, Vec2(0, 0), Vec2(1.0, 0)), -1);
  // Along the pitch from x = 40 at 2 m a cycle: 51.7 after seven steps, 53.0 after eight.
  EXPECT_EQ(cycles_to_leave(kSp, Vec2(40, 0), Vec2(2.0, 0)), 8);
}

TEST(BallRace, AReceiverWhoMustRunStartsACycleAfterTheKick) {
  // A ball along the x axis at 1.2 m a cycle. A teammate standing on its path, starting a cycle
  // late, gets it no later than when it comes within his control where he stands; one 6 m off the
  // path needs a cycle more than when he starts at once.
  auto ball_x = [](int t) { return 0.5 + 1.2 * (1.0 - std::pow(kSp.ball_decay, t)) / (1.0 - kSp.ball_decay); };
  int comes = 1;
  while (12.0 - ball_x(comes) > kType.kickable_area(kSp)) ++comes;
  Scene s(Vec2(0, 0));
  const int on_path = s.mate(Vec2(12, 0), 9);
  RaceOptions ro;
  ro.skip = 0;
  ro.mate_reaction = 1;
  const RaceResult b = race(s.field, Vec2(0.5, 0), Vec2(1.2, 0), ro);
  ASSERT_EQ(b.mate, on_path);
  EXPECT_LE(b.mate_cycle, comes);
  Scene t(Vec2(0, 0));
  const int off_path = t.mate(Vec2(12, 6), 9);
  ro.mate_reaction = 0;
  const RaceResult c = race(t.field, Vec2(0.5, 0), Vec2(1.2, 0), ro);
  ro.mate_reaction = 1;
  const RaceResult d = race(t.field, Vec2(0.5, 0), Vec2(1.2, 0), ro);
  ASSERT_EQ(c.mate, off_path);
  ASSERT_EQ(d.mate, off_path);
  EXPECT_GT(d.mate_cycle, c.mate_cycle);
}

TEST(BallRace, OneKickSpeedAddsToTheBallsVelocity) {
  // From rest: the acceleration limit. A ball already rolling that way goes faster, one rolling
  // against the kick slower, and the ball's top speed caps it.
  EXPECT_NEAR(one_kick_speed(kSp, Vec2::Zero(), 2.0, 30.0), 2.0, 1e-12);
  EXPECT_NEAR(one_kick_speed(kSp, Vec2(0.5, 0), 2.0, 0.0), 2.5, 1e-12);
  EXPECT_NEAR(one_kick_speed(kSp, Vec2(-0.5, 0), 2.0, 0.0), 1.5, 1e-12);
  EXPECT_NEAR(one_kick_speed(kSp, Vec2(2.0, 0), 2.0, 0.0), kSp.ball_speed_max, 1e-12);
}

TEST(OnBall, AnOpenTeammateGetsThePass) {
  // Pressed from the front and the side, one teammate open 12 m away on the left, another
  // covered on the right: the search passes to the open one.
  Scene s(Vec2(-10, 0));
  const int open = s.mate(Vec2(-4, 11), 7);
  const int covered = s.mate(Vec2(2, -8), 8);
  s.opp(Vec2(-8.3, 0.3), 9);
  s.opp(Vec2(-9.5, -1.8), 10);
  s.opp(Vec2(1.6, -8.2), 3);
  s.opp(Vec2(1.0, -6.0), 2);
  const ChainResult r = search_chain(s.field, s.root, unhurried());
  ASSERT_FALSE(r.chain.empty());
  const OnBallAction& a = r.chain.front();
  EXPECT_TRUE(a.kind == OnBallKind::kPass || a.kind == OnBallKind::kThrough) << on_ball_kind_name(a.kind);
  EXPECT_EQ(a.next_holder, open);
  EXPECT_GT(a.chance, 0.8);
  EXPECT_NE(a.next_holder, covered);
}

TEST(OnBall, APassThroughAnOpponentsReachIsRejected) {
  Scene s(Vec2(0, 0));
  const int m = s.mate(Vec2(20, 0), 9);
  s.opp(Vec2(10, 0.8), 4);  // on the lane, halfway
  for (const double arrive : {0.7, 1.5, 2.3}) {
    const double speed = std::min(3.0, arrive + 19.5 * (1.0 - kSp.ball_decay));
    const OnBallAction a = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(20, 0), speed, m);
    EXPECT_LT(a.chance, 0.35) << arrive;
  }
  // Without him the same pass arrives.
  s.field.players.pop_back();
  const OnBallAction a = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(20, 0), 2.0, m);
  EXPECT_EQ(a.next_holder, m);
  EXPECT_GT(a.chance, 0.9);
}

TEST(OnBall, ALongerBallWithTheSameMarginIsLessSure) {
  // Nobody near either lane: a short pass and a long one, each to an unmarked teammate. The
  // long ball gives the opponents more cycles to be where the model did not put them.
  Scene s(Vec2(0, 0));
  const int near_mate = s.mate(Vec2(8, 0), 9);
  const int far_mate = s.mate(Vec2(0, 28), 10);
  s.opp(Vec2(-30, -30), 4);
  const OnBallAction short_pass = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(8, 0), 1.3, near_mate);
  const OnBallAction long_pass = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(0, 28), 2.6, far_mate);
  ASSERT_EQ(short_pass.next_holder, near_mate);
  ASSERT_EQ(long_pass.next_holder, far_mate);
  EXPECT_GT(long_pass.cycles, short_pass.cycles + 5);
  EXPECT_GT(short_pass.chance, 0.9);
  EXPECT_LT(long_pass.chance, short_pass.chance - 0.03);
}

TEST(OnBall, ABallHeReachesJustBeforeItGoesOutIsLessSure) {
  // The same kick into space at 60 degrees, a teammate running onto it ten cycles on, nobody else
  // near: in the middle of the pitch, and 20 m nearer the touch line, where he reaches it a cycle
  // before it crosses the line. If he is late there it is their kick-in.
  const Vec2 aim = geom::polar(30.0, 60.0);
  Scene mid(Vec2(0, 0));
  const int m1 = mid.mate(Vec2(12, 6), 9);
  mid.opp(Vec2(-30, -30), 4);
  Scene wide(Vec2(0, 20));
  const int m2 = wide.mate(Vec2(12, 26), 9);
  wide.opp(Vec2(-30, -30), 4);
  const OnBallAction a = evaluate_kick(mid.field, mid.root, OnBallKind::kSpace, mid.root.ball + aim, 2.0, -1);
  const OnBallAction b = evaluate_kick(wide.field, wide.root, OnBallKind::kSpace, wide.root.ball + aim, 2.0, -1);
  ASSERT_EQ(a.next_holder, m1);
  ASSERT_EQ(b.next_holder, m2);
  ASSERT_EQ(a.cycles, b.cycles);
  EXPECT_EQ(cycles_to_leave(kSp, wide.root.ball, geom::polar(2.0, 60.0)), b.cycles + 1);
  EXPECT_GT(a.chance, 0.9);
  EXPECT_NEAR(b.chance, a.chance * margin_probability(1.0), 1e-9);
}

TEST(OnBall, ADribbleDoesNotEndNextToALine) {
  // Along the touch line 1.5 m inside it: no dribble; 3 m inside, the same one is fine.
  Scene s(Vec2(0, 32.5), 0.0);
  s.opp(Vec2(-30, -30), 4);
  EXPECT_LT(evaluate_dribble(s.field, s.root, 0.0, 8).value, -1e8);
  Scene t(Vec2(0, 31.0), 0.0);
  t.opp(Vec2(-30, -30), 4);
  EXPECT_GT(evaluate_dribble(t.field, t.root, 0.0, 8).chance, 0.9);
}

TEST(OnBall, APassOfSeveralKicksIsLessSure) {
  // The same open pass, in one kick from a well-placed ball and in two from a ball that gives
  // one kick little: the first of two kicks let the ball escape in a fifth of our two-kick
  // passes (s17d), so the two-kick pass is less sure.
  Scene s(Vec2(0, 0));
  const int m = s.mate(Vec2(12, 0), 9);
  s.opp(Vec2(-30, -30), 4);
  const OnBallAction one = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(12, 0), 2.0, m);
  s.root.kick_accel = 0.8;
  const OnBallAction two = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(12, 0), 2.0, m);
  ASSERT_EQ(one.kicks, 1);
  ASSERT_EQ(two.kicks, 2);
  ASSERT_EQ(two.next_holder, m);
  EXPECT_GT(one.chance, 0.9);
  EXPECT_LT(two.chance, 0.81);
}

TEST(OnBall, AnUncertainOpponentMakesAMarginalPassUnsafe) {
  // An opponent 6.5 m off the lane: seen this cycle the pass is safe; unseen for a while (his
  // region 4 m wide) he may be nearer the lane, and the same pass is not.
  Scene s(Vec2(0, 0));
  const int m = s.mate(Vec2(18, 0), 9);
  const int o = s.opp(Vec2(9, 6.5), 4, 0.0);
  const OnBallAction seen = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(18, 0), 2.2, m);
  s.field.players[static_cast<std::size_t>(o)].uncertainty = 4.0;
  const OnBallAction unseen = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(18, 0), 2.2, m);
  EXPECT_EQ(seen.next_holder, m);
  EXPECT_GT(seen.chance, 0.9);
  EXPECT_LT(unseen.chance, 0.5);
  EXPECT_LT(unseen.value, seen.value);
}

TEST(OnBall, AKickLeavesAnOpponentBesideTheBallWhoCannotPlayItNow) {
  // Self at (0, 0), the ball 0.5 m in front, a teammate 12 m behind on the left. An opponent
  // 1.4 m from the ball on the other side, his region 0.5 m: he cannot play the ball this cycle,
  // and the pass leaves before he can step to it.
  Scene s(Vec2(0, 0));
  const int m = s.mate(Vec2(-6, 10), 6);
  s.opp(Vec2(1.4, -1.0), 9, 0.5);
  const OnBallAction pass = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(-6, 10), 1.7, m);
  EXPECT_EQ(pass.kicks, 1);
  EXPECT_EQ(pass.next_holder, m);
  EXPECT_GT(pass.chance, 0.9);
  // The ball in his control now (0.9 m from it): he kicks it as we do, the server sums the two
  // kicks, and ours goes its way about half the time; the rest is lost where the ball is. That
  // still beats holding it beside him.
  s.field.players.back().pos = Vec2(1.3, -0.6);
  const OnBallAction contested = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(-6, 10), 1.7, m);
  EXPECT_NEAR(contested.chance, 0.5 * pass.chance, 0.05);
  EXPECT_EQ(contested.next_holder, m);
  const OnBallAction hold_there = evaluate_hold(s.field, s.root);
  EXPECT_LT(hold_there.chance, 0.1);
  EXPECT_GT(contested.value, hold_there.value);
  // Holding the ball beside him is no safer than it was: he gets to it next cycle.
  s.field.players.back().pos = Vec2(1.4, -1.0);
  EXPECT_LT(evaluate_hold(s.field, s.root).chance, 0.5);
}

TEST(OnBall, AtOurGoalKickNobodyPlaysTheBallInsideOurArea) {
  // The goalie's goal kick along our no. 5, 2 m off its path inside the area, towards their
  // no. 11 on the area's edge (s19c, match 6: judged 0.99 for no. 5 at its second cycle, taken
  // by HELIOS on the edge). At a goal kick our players keep their places until the ball leaves
  // the area: the ball is theirs on the edge.
  Scene s(Vec2(-47.3, 8.8), 170.0);
  s.root.ball = Vec2(-47.0, 9.16);
  s.root.can_dribble = s.root.can_hold = false;
  s.mate(Vec2(-43.7, 7.7), 5);
  const int far = s.mate(Vec2(-12.0, 6.6), 8);
  s.opp(Vec2(-31.8, 3.4), 11, 0.5);
  const OnBallAction play_on = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(-12.0, 6.6), 2.13, far);
  EXPECT_GT(play_on.chance, 0.9);  // the race's no. 5, in play
  s.root.goal_kick = true;
  const OnBallAction goal_kick = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(-12.0, 6.6), 2.13, far);
  EXPECT_LT(goal_kick.chance, 0.1);
  EXPECT_GT(goal_kick.lost_at.x(), -36.5);  // on the edge, not inside
  // A goal kick to a teammate out of the area and away from their man is still ours.
  const int open = s.mate(Vec2(-30.0, 25.0), 4);
  const OnBallAction wide = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(-30.0, 25.0), 2.2, open);
  EXPECT_EQ(wide.next_holder, open);
  EXPECT_GT(wide.chance, 0.8);
}

TEST(OnBall, AnUnguardedGoalIsShotAt) {
  Scene s(Vec2(38, 3));
  s.mate(Vec2(30, -10), 9);
  s.opp(Vec2(20, 0), 4);  // far behind
  const ChainResult r = search_chain(s.field, s.root, unhurried());
  ASSERT_FALSE(r.chain.empty());
  EXPECT_EQ(r.chain.front().kind, OnBallKind::kShot);
  EXPECT_GT(r.chain.front().chance, 0.9);
}

TEST(OnBall, AGoalieOnTheLineCutsTheShotChanceAtHisSide) {
  // From 16 m, the goalie standing at the left post: a shot at that post is stopped, one at the
  // far post has a chance the intercept model computes, not one guessed from distance.
  Scene s(Vec2(36.5, 0));
  s.opp(Vec2(51.5, 5.5), 1, 0.0, true);
  const OnBallAction near = evaluate_shot(s.field, s.root, 6.0);
  const OnBallAction far = evaluate_shot(s.field, s.root, -6.0);
  EXPECT_LT(near.chance, 0.1);
  EXPECT_GT(far.chance, 0.5);
  // With no goalie at all both go in.
  s.field.players.pop_back();
  EXPECT_GT(evaluate_shot(s.field, s.root, 6.0).chance, 0.9);
}

TEST(OnBall, ADribbleKeepsTheBallAwayFromANearOpponent) {
  // Facing +y with an opponent 3.5 m away behind on the right: dribbling towards him is lost,
  // straight on away from him is kept, and the best dribble ends farther from him.
  Scene s(Vec2(0, 0), 90.0);
  const Vec2 opp(2.5, -2.5);
  s.opp(opp, 5);
  EXPECT_LT(evaluate_dribble(s.field, s.root, -45.0, 4).chance, 0.1);
  EXPECT_LT(evaluate_dribble(s.field, s.root, 0.0, 8).chance, 0.1);
  EXPECT_GT(evaluate_dribble(s.field, s.root, 90.0, 8).chance, 0.9);
  ActionOptions only_dribbles;
  only_dribbles.passes = only_dribbles.through = only_dribbles.space = false;
  only_dribbles.shots = only_dribbles.hold = false;
  const auto acts = generate_actions(s.field, s.root, only_dribbles);
  ASSERT_FALSE(acts.empty());
  const OnBallAction* best = &acts.front();
  for (const auto& a : acts)
    if (a.value > best->value) best = &a;
  EXPECT_GT(geom::dist(best->end, opp), geom::dist(s.root.ball, opp) + 2.0);
  EXPECT_GT(best->chance, 0.9);
}

TEST(OnBall, TheChainFindsPassThenShotWhereNoSingleActionShoots) {
  // Wide on the right, 28 m from goal, every shot blocked by two defenders and the goalie on the
  // near post; a teammate free in the middle 13 m out: pass, then he shoots at the far post.
  Scene s(Vec2(33, -20), 90.0);
  const int m = s.mate(Vec2(40, 2), 9);
  s.opp(Vec2(51.0, -5.5), 1, 0.0, true);
  s.opp(Vec2(41.0, -13.0), 2);
  s.opp(Vec2(44.0, -10.5), 3);
  s.opp(Vec2(35.0, -23.0), 4);
  s.opp(Vec2(30.0, -18.0), 5);
  for (const auto& a : generate_actions(s.field, s.root)) {
    if (a.kind == OnBallKind::kShot) {
      EXPECT_LT(a.chance, 0.1);
    }
  }
  ChainOptions one = unhurried();
  one.max_depth = 1;
  const ChainResult single = search_chain(s.field, s.root, one);
  ASSERT_EQ(single.chain.size(), 1u);
  EXPECT_NE(single.chain.front().kind, OnBallKind::kShot);
  const ChainResult chain = search_chain(s.field, s.root, unhurried());
  ASSERT_GE(chain.chain.size(), 2u);
  EXPECT_TRUE(chain.chain[0].kind == OnBallKind::kPass || chain.chain[0].kind == OnBallKind::kThrough);
  EXPECT_EQ(chain.chain[0].next_holder, m);
  EXPECT_EQ(chain.chain[1].kind, OnBallKind::kShot);
  EXPECT_GT(chain.chain[1].target.y(), 0.0);  // the far post, away from the goalie
  EXPECT_GT(chain.chain[1].chance, 0.5);
  EXPECT_GT(chain.value, single.value + 50.0);
}

TEST(OnBall, ATeammateBesideTheKickDoesNotReceiveIt) {
  // Two of ours at the ball: a 20 m pass at an opponent standing on its lane is lost, even with
  // the other one a metre from the kick (before, the race had him receive it at once, chance 1).
  Scene s(Vec2(0, 0));
  const int beside = s.mate(Vec2(0.8, 0.9), 7);
  const int far_mate = s.mate(Vec2(20, 0), 9);
  s.opp(Vec2(10, 0.5), 4);
  const OnBallAction a = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(20, 0), 2.0, far_mate);
  EXPECT_NE(a.next_holder, beside);
  EXPECT_LT(a.chance, 0.35);
  // A slow ball he can still reach on its second cycle is his.
  const OnBallAction slow = evaluate_kick(s.field, s.root, OnBallKind::kPass, Vec2(20, 0), 0.6, far_mate);
  EXPECT_EQ(slow.next_holder, beside);
  EXPECT_GE(slow.cycles, 2);
}

TEST(OnBall, AnOpponentArrivingAfterTheDribbleOnlyPressesIt) {
  // An opponent 11 m ahead on the left: a 4-dash dribble straight on ends before he gets to the
  // ball, so it is not lost the way a ball he races us to is (a tie: 0.31). Arriving one cycle
  // after it ends counts as two cycles of margin.
  Scene s(Vec2(0, 0), 0.0);
  s.opp(Vec2(9.5, 5.0), 5);
  const OnBallAction d = evaluate_dribble(s.field, s.root, 0.0, 4);
  RaceField f = s.field;
  for (auto& p : f.players)
    if (!p.teammate) p.control += 0.5;
  RaceOptions ro;
  ro.mates = false;
  ro.skip = 0;
  ro.horizon = d.cycles + 3;
  const RaceResult r = race(f, s.root.ball, geom::polar(d.speed, 0.0), ro);
  ASSERT_GE(r.opp, 0);
  ASSERT_GT(r.opp_cycle, d.cycles);
  EXPECT_NEAR(d.chance, margin_probability(r.opp_cycle - d.cycles + 1.0), 1e-9);
  EXPECT_GT(d.chance, 0.9);
}

TEST(OnBall, ATeammateRunningAwayIsRacedFacingHisRun) {
  // Body unseen for 5 cycles: running at 1 m a cycle he is taken to face his run; standing, or
  // seen lately, as before.
  world::PlayerState p;
  p.vel = Vec2(0.0, -1.0);
  p.body = 90.0;
  p.body_age = 5;
  ASSERT_TRUE(mate_race_body(p).has_value());
  EXPECT_NEAR(*mate_race_body(p), -90.0, 1e-9);
  p.body_age = 1;
  EXPECT_NEAR(*mate_race_body(p), 90.0, 1e-9);
  p.body_age = 5;
  p.vel = Vec2(0.1, 0.0);
  EXPECT_FALSE(mate_race_body(p).has_value());
  // A pass across his run: with his body unknown the race gives him one turn; facing his run at
  // full speed a turn gets him only 30 degrees round, and he gets the ball later.
  Scene s(Vec2(0, 0));
  const int m = s.mate(Vec2(2, 11), 9);
  s.field.players[static_cast<std::size_t>(m)].vel = Vec2(0.0, -1.0);
  s.opp(Vec2(17, 15), 4);
  const Vec2 lead(8.0, 13.0);
  const OnBallAction unknown = evaluate_kick(s.field, s.root, OnBallKind::kPass, lead, 2.0, m);
  s.field.players[static_cast<std::size_t>(m)].body = -90.0;
  const OnBallAction facing = evaluate_kick(s.field, s.root, OnBallKind::kPass, lead, 2.0, m);
  EXPECT_EQ(unknown.next_holder, m);
  EXPECT_GT(facing.cycles, unknown.cycles);
}

TEST(OnBall, HoldingGetsDearerTheLongerTheBallIsHeld) {
  // Each cycle already held costs a metre more, up to 15: the same hold, held 0, 5 and 40 cycles.
  Scene s(Vec2(0, 0));
  s.opp(Vec2(6, 3), 5);
  const OnBallAction fresh = evaluate_hold(s.field, s.root);
  s.root.held_cycles = 5;
  const OnBallAction held = evaluate_hold(s.field, s.root);
  s.root.held_cycles = 40;
  const OnBallAction long_held = evaluate_hold(s.field, s.root);
  EXPECT_NEAR(fresh.success_value - held.success_value, 5.0, 1e-9);
  EXPECT_NEAR(fresh.success_value - long_held.success_value, 13.0, 1e-9);
  EXPECT_NEAR(held.chance, fresh.chance, 1e-12);
}

TEST(OnBall, OffsideTeammatesAreNotPassedTo) {
  Scene s(Vec2(10, 0));
  const int m = s.mate(Vec2(30, 0), 9);
  s.opp(Vec2(25, 10), 4);
  s.root.offside_x = 25.0;
  for (const auto& a : generate_actions(s.field, s.root)) EXPECT_NE(a.next_holder, m);
}

TEST(FieldValue, KeepingTheBallAheadIsWorthMoreThanLosingItAtHome) {
  EXPECT_GT(FieldValue::ours(Vec2(30, 0)), FieldValue::ours(Vec2(0, 0)));
  EXPECT_GT(FieldValue::ours(Vec2(40, 0)), FieldValue::ours(Vec2(40, 25)));
  EXPECT_LT(FieldValue::theirs(Vec2(-40, 0)), FieldValue::theirs(Vec2(0, 0)));
  EXPECT_LT(FieldValue::theirs(Vec2(40, 0)), FieldValue::ours(Vec2(0, 0)));
  // Beyond x = 15 having the ball is worth what losing it there costs them, mirrored.
  EXPECT_NEAR(FieldValue::ours(Vec2(20, 5)), -FieldValue::theirs(Vec2(-20, 5)), 1e-9);
  // Deep in our half keeping it is worth less than their winning it at the halfway line (the
  // measured goals against after possessions that start there), and nothing on our goal line.
  EXPECT_LT(FieldValue::ours(Vec2(-45, 0)), FieldValue::theirs(Vec2(0, 0)));
  EXPECT_GT(FieldValue::ours(Vec2(-30, 0)), FieldValue::theirs(Vec2(-30, 0)) + 40.0);
  EXPECT_NEAR(FieldValue::ours(Vec2(-52.5, 0)), FieldValue::value(Vec2(-52.5, 0)), 1e-9);
}

TEST(OnBallActions, AFailedKickIntoOurGoalIsAGoalAgainst) {
  EXPECT_TRUE(heads_into_our_goal(Vec2(-40.0, -3.0), Vec2(-2.7, 1.5), kSp.ball_decay));
  EXPECT_FALSE(heads_into_our_goal(Vec2(-40.0, -3.0), Vec2(-2.7, -2.5), kSp.ball_decay));  // wide of the post
  EXPECT_FALSE(heads_into_our_goal(Vec2(-20.0, 0.0), Vec2(-1.0, 0.0), kSp.ball_decay));    // stops 16 m short
  EXPECT_FALSE(heads_into_our_goal(Vec2(-40.0, 0.0), Vec2(1.0, 0.0), kSp.ball_decay));
  // The same touch towards a teammate in front of our goal, once along the goal line's way
  // and once across it: the one that would go in if he missed it is worth less.
  Scene s(Vec2(-40.0, -3.0));
  s.mate(Vec2(-47.0, 1.0), 6);
  s.opp(Vec2(-36.0, -8.0), 11);
  const OnBallAction in = evaluate_touch(s.field, s.root, OnBallKind::kSpace, Vec2(-2.2, 1.25), -1);
  EXPECT_DOUBLE_EQ(in.failure_value, -FieldValue::kGoal);
  const OnBallAction away = evaluate_touch(s.field, s.root, OnBallKind::kSpace, Vec2(-0.5, 2.5), -1);
  EXPECT_GT(away.failure_value, -FieldValue::kGoal);
}

}  // namespace
}  // namespace parallax::tactics
