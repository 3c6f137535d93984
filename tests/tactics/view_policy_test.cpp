// The view policy in constructed worlds: where the head goes, which width, where the focus.
#include "tactics/view_policy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geom/angle.h"

namespace parallax::tactics {
namespace {

using rcss::ViewWidth;

ViewTarget player(const Vec2& p, double sigma, double weight) {
  ViewTarget t;
  t.pos = p;
  t.sigma = sigma;
  t.weight = weight;
  return t;
}

ViewTarget ball_at(const Vec2& p, double sigma, double growth = 0.1) {
  ViewTarget t;
  t.ball = true;
  t.required = true;
  t.pos = p;
  t.sigma = sigma;
  t.growth = growth;
  t.weight = 8.0;
  return t;
}

bool in_cone(const Vec2& self, double head, double half, const Vec2& p) {
  return std::fabs(geom::angle_diff_deg(geom::dir_deg(p - self), head)) <= half;
}

TEST(ViewPolicy, NeckCanHoldAPointWithinNeckRangePlusHalfTheCone) {
  // Narrow: 30 degrees each side; the neck -90..90: up to 120 degrees from the body either way.
  EXPECT_TRUE(neck_can_hold(120.0, 0.0, rcss::ViewWidth::kNarrow, 90.0, -90.0, 90.0));
  EXPECT_FALSE(neck_can_hold(121.0, 0.0, rcss::ViewWidth::kNarrow, 90.0, -90.0, 90.0));
  EXPECT_TRUE(neck_can_hold(-110.0, 0.0, rcss::ViewWidth::kNarrow, 90.0, -90.0, 90.0, 10.0));
  EXPECT_FALSE(neck_can_hold(-111.0, 0.0, rcss::ViewWidth::kNarrow, 90.0, -90.0, 90.0, 10.0));
  // Angles wrap: a body at 97 and a point at -84 are 179 degrees apart; wide holds it, narrow not.
  EXPECT_FALSE(neck_can_hold(-84.0, 97.0, rcss::ViewWidth::kNarrow, 90.0, -90.0, 90.0));
  EXPECT_TRUE(neck_can_hold(-84.0, 97.0, rcss::ViewWidth::kWide, 90.0, -90.0, 90.0));
}

TEST(ViewPolicy, SeeTimingFollowsTheServersCounter) {
  EXPECT_EQ(cycles_to_next_see(ViewWidth::kNarrow, 0), 1);
  EXPECT_EQ(cycles_to_next_see(ViewWidth::kNormal, 0), 2);
  EXPECT_EQ(cycles_to_next_see(ViewWidth::kNormal, 1), 1);
  EXPECT_EQ(cycles_to_next_see(ViewWidth::kWide, 1), 2);
  EXPECT_EQ(cycles_to_next_see(ViewWidth::kWide, 5), 1);
  EXPECT_DOUBLE_EQ(view_half_angle(ViewWidth::kNarrow), 30.0);
  EXPECT_DOUBLE_EQ(view_half_angle(ViewWidth::kNormal), 60.0);
  EXPECT_DOUBLE_EQ(view_half_angle(ViewWidth::kWide), 90.0);
}

TEST(ViewPolicy, LooksAtTheLargestWeightedUncertainty) {
  // Three players the same distance away, left, ahead and right, too far apart for one normal
  // cone. The one with the largest weight x error gets the look, whatever its weight or error
  // alone says: a fresh important one loses to a stale medium one.
  ViewSetup s;
  s.normal_ok = true;
  s.narrow_ok = s.wide_ok = false;
  s.cycles_since_see = 1;
  const Vec2 left(0, 20), ahead(20, 0), right(0, -20);
  std::vector<ViewTarget> t{player(left, 0.2, 5.0), player(ahead, 1.0, 1.0), player(right, 4.0, 1.0)};
  const ViewPlan p = plan_view(s, t);
  EXPECT_EQ(p.next_see_in, 1);
  EXPECT_TRUE(in_cone(s.self, s.body_next + p.neck, 60.0, right)) << p.neck;
  EXPECT_FALSE(in_cone(s.self, s.body_next + p.neck, 60.0, left)) << p.neck;
  // Raise the left one's error: now it is the most needed.
  t[0].sigma = 4.0;
  const ViewPlan q = plan_view(s, t);
  EXPECT_TRUE(in_cone(s.self, s.body_next + q.neck, 60.0, left)) << q.neck;
  // The look costs less than looking the other way.
  EXPECT_LT(plan_cost(s, t, ViewWidth::kNormal, q.neck), plan_cost(s, t, ViewWidth::kNormal, -60.0));
}

TEST(ViewPolicy, TheBallStaysInEveryCone) {
  // A stale, heavy player about 120 degrees away from the ball: no normal cone holds both, and
  // the ball wins.
  ViewSetup s;
  s.narrow_ok = s.wide_ok = false;
  s.cycles_since_see = 1;
  const Vec2 ball(15, -8);  // about -28 degrees
  std::vector<ViewTarget> t{ball_at(ball, 0.3), player(Vec2(0, 20), 8.0, 5.0)};
  const ViewPlan p = plan_view(s, t);
  EXPECT_TRUE(in_cone(s.self, p.neck, 60.0, ball)) << p.neck;
  EXPECT_FALSE(in_cone(s.self, p.neck, 60.0, Vec2(0, 20))) << p.neck;
  // With the ball sensed anyway (within visible_distance) the head goes to the player.
  t[0].pos = Vec2(1.0, -0.5);
  const ViewPlan q = plan_view(s, t);
  EXPECT_TRUE(in_cone(s.self, q.neck, 60.0, Vec2(0, 20))) << q.neck;
}

TEST(ViewPolicy, NarrowWhenTheBallIsContestedWideWhenTheFieldIsStale) {
  ViewSetup s;
  s.cycles_since_see = 0;
  // A ball 6 m away with a player at it (its error grows fast) and the players around it
  // fresh: seeing it every cycle is worth more than a wider look.
  std::vector<ViewTarget> contested{ball_at(Vec2(6, 0), 0.1, 0.9), player(Vec2(6.5, 0.5), 0.2, 2.0),
                                    player(Vec2(10, -3), 0.3, 1.0)};
  EXPECT_EQ(plan_view(s, contested).width, ViewWidth::kNarrow);
  // A still ball far away, well known, and many stale players spread over 180 degrees in front,
  // with a see of any width due next cycle: the wide view gets them all in one see.
  s.cycles_since_see = 2;
  std::vector<ViewTarget> stale{ball_at(Vec2(40, 0), 0.3, 0.05)};
  for (double a = -85; a <= 85; a += 17) stale.push_back(player(geom::polar(18.0, a), 3.0, 1.0));
  EXPECT_EQ(plan_view(s, stale).width, ViewWidth::kWide);
}

TEST(ViewPolicy, KeepsTheCurrentWidthWhenNothingIsClearlyBetter) {
  // One well-known still object ahead: every width costs about the same, and the current one
  // is kept whichever it is.
  ViewSetup s;
  const std::vector<ViewTarget> t{ball_at(Vec2(20, 0), 0.2, 0.02)};
  for (ViewWidth w : {ViewWidth::kNarrow, ViewWidth::kNormal, ViewWidth::kWide}) {
    s.current = w;
    s.cycles_since_see = see_interval(w) - 1;  // a see is due next cycle for each
    EXPECT_EQ(plan_view(s, t).width, w);
  }
}

TEST(ViewPolicy, StaysWithinTheNeckRange) {
  // The stale player is 107 degrees off the body: the neck turns far enough to see him and no
  // further than its limit.
  ViewSetup s;
  s.narrow_ok = s.wide_ok = false;
  const Vec2 p_pos(-3, 10);
  const ViewPlan p = plan_view(s, {player(p_pos, 5.0, 3.0)});
  EXPECT_LE(std::fabs(p.neck), 90.0);
  EXPECT_TRUE(in_cone(s.self, p.neck, 60.0, p_pos)) << p.neck;
}

TEST(ViewPolicy, SightingErrorShrinksWithTheFocusOnTheObject) {
  // Without a focus (fd = d) the printed distance carries the whole quantisation error of d;
  // with the focus on the object (fd = 0) half of it; a focus far away adds its own.
  const double d = 30.0;
  const double none = sighting_sigma(d, d), on = sighting_sigma(d, 0.0), far = sighting_sigma(d, 2 * d);
  EXPECT_NEAR(none, 0.05127 * d / std::sqrt(3.0), 0.02);
  EXPECT_NEAR(on / none, 0.5, 0.03);
  EXPECT_GT(far, on);
  EXPECT_LT(sighting_sigma(5.0, 5.0), sighting_sigma(10.0, 10.0));
}

TEST(ViewPolicy, FocusGoesWhereItCutsTheWeightedErrorMost) {
  const Vec2 me(0, 0);
  // Two objects in the cone, in nearly the same direction at 10 m and 30 m, the far one needed
  // twice as much: the focus on it halves its error and adds less to the near one's.
  std::vector<ViewTarget> t{player(Vec2(10, 0.5), 0.5, 1.0), player(Vec2(30, -1), 0.5, 2.0)};
  const FocusChoice f = choose_focus(me, 0.0, 60.0, t);
  EXPECT_EQ(f.target, 1);
  EXPECT_NEAR(f.dist, std::hypot(30.0, 1.0), 1e-6);
  EXPECT_NEAR(f.dir, geom::dir_deg(Vec2(30, -1)), 1e-6);
  // A heavy near object to one side and a far light one to the other: the focus on the far
  // one would make the near one's error larger, so the focus goes on the near one.
  std::vector<ViewTarget> u{player(Vec2(4, 3), 0.5, 10.0), player(Vec2(25, -20), 0.5, 1.0)};
  EXPECT_EQ(choose_focus(me, 0.0, 60.0, u).target, 0);
  // Objects outside the cone and beyond the visible distance do not count; nothing left: the
  // observer.
  EXPECT_EQ(choose_focus(me, 0.0, 60.0, {player(Vec2(-20, 0), 1, 1)}).target, -1);
  // Beyond max_focus_dist the focus stops at it on the object's line.
  const FocusChoice g = choose_focus(me, 0.0, 60.0, {player(Vec2(55, 0), 1, 1)});
  EXPECT_EQ(g.target, 0);
  EXPECT_DOUBLE_EQ(g.dist, 40.0);
}

TEST(ViewPolicy, FocusKeepsTheNearBallSharp) {
  // The ball 1.5 m away (within the visible distance) and two players 18-20 m off in the cone: a
  // focus on a player would cut their errors, but the server quantises the near ball against the
  // focus too, and its error would grow from about 0.05 m to 0.29 m, a tenth of a kick's power.
  // The ball is in the cone: the focus goes on it or stays at the observer, never on the far
  // players.
  const Vec2 me(0, 0);
  std::vector<ViewTarget> t{ball_at(Vec2(1.5, 0.2), 0.1), player(Vec2(18, 2), 0.5, 3.0), player(Vec2(20, -3), 0.5, 3.0)};
  t[0].weight = 16.0;
  const FocusChoice f = choose_focus(me, 0.0, 30.0, t);
  EXPECT_TRUE(f.target == -1 || f.target == 0) << f.target;
  EXPECT_LT(f.dist, 3.0);
  // The same ball behind him (sensed, not in the cone) still counts, though it cannot hold the
  // focus: the far players do not get it either.
  t[0].pos = Vec2(-1.5, 0.2);
  const FocusChoice g = choose_focus(me, 0.0, 30.0, t);
  EXPECT_EQ(g.target, -1);
  // Without the ball the focus goes on a far player (the check that they would have won it).
  t.erase(t.begin());
  EXPECT_GE(choose_focus(me, 0.0, 30.0, t).target, 0);
}

}  // namespace
}  // namespace parallax::tactics

namespace parallax::tactics {
namespace {

TEST(ViewPolicy, AContestedBallBesideUsStaysInTheCone) {
  // The ball 1.5 m away with an opponent at it, and a stale player on the other side: sensed
  // now, it may be kicked out of the sense radius before the see, so the cone keeps it; an
  // uncontested one is left to the sense radius and the head goes to the player.
  ViewSetup s;
  s.narrow_ok = s.wide_ok = false;
  s.cycles_since_see = 1;
  ViewTarget b;
  b.ball = b.required = true;
  b.pos = Vec2(-0.5, 1.5);  // 108 degrees left of the body
  b.sigma = 0.1;
  b.weight = 8.0;
  ViewTarget p;
  p.pos = Vec2(15, -10);
  p.sigma = 5.0;
  std::vector<ViewTarget> t{b, p};
  const ViewPlan free_ball = plan_view(s, t);
  EXPECT_LT(std::fabs(geom::angle_diff_deg(geom::dir_deg(p.pos), free_ball.neck)), 60.0) << free_ball.neck;
  t[0].contested = true;
  t[0].growth = 0.9;
  const ViewPlan kept = plan_view(s, t);
  EXPECT_LT(std::fabs(geom::angle_diff_deg(geom::dir_deg(b.pos), kept.neck)), 60.0) << kept.neck;
}

}  // namespace
}  // namespace parallax::tactics
