// Where the player looks: at the ball while it is seen, still towards its estimate for a while
// after it was lost (rather than sweeping away from it), and a sweep once it is long gone.
#include <gtest/gtest.h>

#include <cstdlib>

#include "support/server_messages.h"
#include "tactics/team_decision.h"
#include "world/world_model.h"

namespace parallax::tactics {
namespace {

using test::make_see;
using test::parse;
using test::sb;

struct Look {
  double body_turn = 0;  // the turn this cycle (0 when none)
  std::optional<double> neck;
};

Look look(const std::vector<rcss::Command>& cmds) {
  Look l;
  for (const auto& c : cmds) {
    if (c.kind == rcss::CommandKind::kTurn) l.body_turn = std::atof(c.text.c_str() + 6);
    if (c.kind == rcss::CommandKind::kTurnNeck) l.neck = std::atof(c.text.c_str() + 11);
  }
  return l;
}

// Seen five cycles at about 20 degrees left of the head, then no see for `unseen` cycles.
world::WorldModel ball_lost_for(int unseen) {
  const geom::Vec2 me(10.0, -5.0), ball(20.0, -1.4);
  world::WorldModel wm("Parallax");
  wm.on_message(parse("(init l 7 play_on)"));
  int t = 1;
  for (; t <= 5; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me, 0.0, ball)));
  }
  for (int k = 0; k < unseen; ++k, ++t) wm.on_message(parse(sb(t)));
  return wm;
}

TEST(Neck, KeepsLookingAtTheEstimateOfABallLostLately) {
  const world::WorldModel wm = ball_lost_for(4);
  ASSERT_EQ(wm.ball().age, 4);
  TeamDecision decision(FormationSet::builtin());
  const Look l = look(decision.decide(wm));
  ASSERT_TRUE(l.neck.has_value());
  const double expected = geom::dir_deg(wm.ball().pos - wm.self().pos) - wm.self().body;
  EXPECT_NEAR(l.body_turn + *l.neck, expected, 3.0);
}

TEST(Neck, SweepsOnceTheBallIsLongGone) {
  const world::WorldModel wm = ball_lost_for(15);
  ASSERT_GT(wm.ball().age, 12);
  TeamDecision decision(FormationSet::builtin());
  const Look l = look(decision.decide(wm));
  ASSERT_TRUE(l.neck.has_value());
  // A wide view sweeping: the whole 180-degree cone per step.
  EXPECT_NEAR(std::fabs(*l.neck), 90.0, 1e-6);
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

world::WorldModel seeing_ball(int unum, bool goalie, const geom::Vec2& me, const geom::Vec2& ball) {
  world::WorldModel wm("Parallax");
  wm.on_message(parse("(init l " + std::to_string(unum) + " play_on)"));
  wm.game().set_goalie(goalie);
  for (int t = 1; t <= 3; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me, 0.0, ball)));
  }
  return wm;
}

// The changes to the narrow view a fresh decision sends for `wm`.
int narrowed(const world::WorldModel& wm) {
  TeamDecision d(FormationSet::builtin());
  int changes = 0;
  for (const auto& c : d.decide(wm)) changes += c.text.rfind("(change_view narrow", 0) == 0;
  return changes;
}

TEST(ViewWidth, TheGoalieNarrowsHisViewWithTheBallNearOurGoal) {
  // The decision sends the change to narrow once, while the server still reports the normal
  // width.
  EXPECT_EQ(narrowed(seeing_ball(1, true, {-50, 0}, {-30, 5})), 1);
}

// A field player in play with the wide view in force (a see every third cycle).
world::WorldModel wide_view_with_ball_at(const geom::Vec2& me, const geom::Vec2& ball) {
  world::WorldModel wm("Parallax");
  wm.on_message(parse("(init l 7 play_on)"));
  // Teammates and opponents all round him, far apart: more to see than a narrow cone holds.
  std::vector<test::SeenPlayer> players;
  for (int k = 0; k < 8; ++k)
    players.push_back({k % 2 ? "Parallax" : "Other", 2 + k, me + geom::polar(8.0 + 2.0 * k, -160.0 + 40.0 * k)});
  for (int t = 1; t <= 3; ++t) {
    wm.on_message(parse(test::sb_with(t, "(view_mode high normal)", "(view_mode high wide)")));
    wm.on_message(parse(test::add_players(make_see(t, me, 0.0, ball), me, 0.0, players)));
  }
  return wm;
}

TEST(ViewWidth, OnTheBallAFieldPlayerSeesEveryCycle) {
  // With the ball at his feet (or his within two cycles) the ball and his body must be fresh at
  // the kick: the narrow view, a see every cycle.
  const geom::Vec2 me(10.0, -5.0);
  ASSERT_TRUE(wide_view_with_ball_at(me, me + geom::Vec2(0.6, 0.0)).ball_kickable());
  EXPECT_EQ(narrowed(wide_view_with_ball_at(me, me + geom::Vec2(0.6, 0.0))), 1);
  EXPECT_EQ(narrowed(wide_view_with_ball_at(me, me + geom::Vec2(1.8, 0.3))), 1);
}

}  // namespace
}  // namespace parallax::tactics
