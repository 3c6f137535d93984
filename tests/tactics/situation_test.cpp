// The cycle's situation from a constructed world model: who marks whom near our goal.
#include "tactics/situation.h"

#include <gtest/gtest.h>

#include "support/server_messages.h"
#include "world/world_model.h"

namespace parallax::tactics {
namespace {

// The scene of s1, match 1, cycle 566 as our no. 2 saw it, with our no. 4 `presser_gap` m from
// the ball.
world::WorldModel byline_cross(double presser_gap) {
  const Vec2 me(-44.7, 5.5), ball(-50.5, 18.0), forward(-43.0, -6.0);
  world::WorldModel wm("Parallax");
  wm.on_message(test::parse("(init l 2 before_kick_off)"));
  wm.on_message(test::parse("(hear 0 referee play_on)"));
  wm.on_message(test::parse(test::sb(1)));
  const double head = geom::dir_deg(ball - me);
  wm.on_message(test::parse(test::add_players(test::make_see(1, me, head, ball), me, head,
                                              {{"HELIOS", 11, ball + Vec2(0.6, 0.3)},
                                               {"HELIOS", 9, Vec2(-42.0, 25.0)},
                                               {"Parallax", 4, ball + Vec2(-presser_gap, 0.0)},
                                               {"Parallax", 5, Vec2(-44.0, 17.9)},
                                               {"Parallax", 3, Vec2(-45.7, 22.8)}})));
  wm.on_message(test::parse(test::sb(2)));
  const double back = geom::dir_deg(forward - me);
  wm.on_message(test::parse(test::add_players(test::make_see(2, me, back, ball, nullptr, false), me, back,
                                              {{"HELIOS", 10, forward}, {"Parallax", 7, Vec2(-31.0, -7.0)}})));
  return wm;
}

// Their winger has the ball at our byline; their forward arrives at the far post, 12 m from us
// (our no. 2, a centre back in front of goal) and further from everyone else. s1, match 1,
// cycle 566: our no. 2 had stood guarding an empty "cut-back zone" (a place, not a player) while
// a midfielder 12 m behind the forward was given him; the forward scored from the cross.
TEST(Situation, TheCentreBackMarksTheForwardArrivingAtTheFarPost) {
  const world::WorldModel wm = byline_cross(1.2);
  const Situation s = build_situation(wm, FormationSet::builtin());
  ASSERT_TRUE(s.they_win_ball);
  const Assignment* mine = my_mark(s, 2);
  ASSERT_NE(mine, nullptr);
  EXPECT_EQ(mine->opponent_unum, 10);
  // Every mark is on a player the world model knows.
  for (const auto& a : s.marks) {
    ASSERT_GE(a.opponent_index, 0);
    ASSERT_LT(a.opponent_index, static_cast<int>(wm.opponents().size()));
  }
}

// Our presser reaches the holder: both can kick the ball. The ball is still theirs to the rest of
// us, who keep marking (the centre back the forward at the far post).
TEST(Situation, ABallBothSidesCanKickIsTheirs) {
  const world::WorldModel wm = byline_cross(0.7);
  const Situation s = build_situation(wm, FormationSet::builtin());
  ASSERT_EQ(s.their_cycles, 0);
  ASSERT_EQ(s.our_cycles, 0);
  EXPECT_TRUE(s.they_win_ball);
  const Assignment* mine = my_mark(s, 2);
  ASSERT_NE(mine, nullptr);
  EXPECT_EQ(mine->opponent_unum, 10);
}

}  // namespace
}  // namespace parallax::tactics
