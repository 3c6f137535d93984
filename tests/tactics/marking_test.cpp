// Marking: the assignment solver against brute force, the one-to-one and order-independent
// assignment of marks, danger's ordering and the mark spot's geometry.
#include "tactics/marking.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <tuple>

#include "tactics/goalie_geometry.h"

namespace parallax::tactics {
namespace {

double total(const std::vector<std::vector<double>>& cost, const std::vector<int>& cols) {
  double s = 0.0;
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i] >= 0) s += cost[i][static_cast<std::size_t>(cols[i])];
  return s;
}

// The smallest total over every one-to-one assignment of min(rows, cols) pairs.
double brute_force(const std::vector<std::vector<double>>& cost) {
  const std::size_t n = cost.size(), m = cost[0].size();
  std::vector<int> perm(std::max(n, m));
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e18;
  do {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (perm[i] < static_cast<int>(m)) s += cost[i][static_cast<std::size_t>(perm[i])];
    best = std::min(best, s);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

void expect_one_to_one(const std::vector<int>& cols, std::size_t rows, std::size_t width) {
  ASSERT_EQ(cols.size(), rows);
  std::set<int> seen;
  std::size_t assigned = 0;
  for (int c : cols) {
    if (c < 0) continue;
    ++assigned;
    EXPECT_LT(c, static_cast<int>(width));
    EXPECT_TRUE(seen.insert(c).second) << "column " << c << " used twice";
  }
  EXPECT_EQ(assigned, std::min(rows, width));
}

TEST(MarkingAssignment, OptimalOnHandMatrices) {
  const std::vector<std::vector<double>> square = {{4, 1, 3}, {2, 0, 5}, {3, 2, 2}};
  EXPECT_EQ(min_cost_assignment(square), (std::vector<int>{1, 0, 2}));
  // Greedy takes the 1 in row 0 and is left with the 100; the optimum pays 2 + 2.
  const std::vector<std::vector<double>> greedy_fails = {{1, 2}, {2, 100}};
  EXPECT_EQ(min_cost_assignment(greedy_fails), (std::vector<int>{1, 0}));
  // Rectangular both ways: two rows on three columns, three rows on two (one row left out).
  const std::vector<std::vector<double>> wide = {{5, 1, 2}, {1, 3, 9}};
  EXPECT_EQ(min_cost_assignment(wide), (std::vector<int>{1, 0}));
  const std::vector<std::vector<double>> tall = {{1, 10}, {2, 3}, {10, 1}};
  EXPECT_EQ(min_cost_assignment(tall), (std::vector<int>{0, -1, 1}));
  // Negative costs (danger bonuses) are fine.
  const std::vector<std::vector<double>> negative = {{-5, -1}, {-4, -3}};
  EXPECT_DOUBLE_EQ(total(negative, min_cost_assignment(negative)), -8.0);
}

TEST(MarkingAssignment, EdgeCases) {
  EXPECT_TRUE(min_cost_assignment({}).empty());
  EXPECT_EQ(min_cost_assignment({{}, {}}), (std::vector<int>{-1, -1}));
  EXPECT_EQ(min_cost_assignment({{1, 2}, {3}}), (std::vector<int>{-1, -1}));  // ragged
  EXPECT_EQ(min_cost_assignment({{7}}), (std::vector<int>{0}));
  // A non-finite entry is never used while a finite choice exists.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(min_cost_assignment({{inf, 1}, {2, 50}}), (std::vector<int>{1, 0}));
}

TEST(MarkingAssignment, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-20.0, 60.0);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(trial % 6);
    const std::size_t m = 1 + static_cast<std::size_t>((trial / 6) % 6);
    std::vector<std::vector<double>> cost(n, std::vector<double>(m));
    for (auto& row : cost)
      for (double& c : row) c = trial % 3 == 0 ? std::round(u(rng) / 10.0) : u(rng);  // ties too
    const auto cols = min_cost_assignment(cost);
    expect_one_to_one(cols, n, m);
    EXPECT_NEAR(total(cost, cols), brute_force(cost), 1e-9) << n << "x" << m << " trial " << trial;
  }
}

MarkOpponent opp(int unum, double x, double y) {
  MarkOpponent o;
  o.unum = unum;
  o.pos = Vec2(x, y);
  return o;
}

Marker marker(int unum, double x, double y) { return Marker{unum, Vec2(x, y), Vec2(x, y)}; }

// A defensive picture: the ball on their right wing in our half, five attackers, four markers.
struct Picture {
  std::vector<Marker> markers = {marker(2, -38, -12), marker(3, -40, -3), marker(4, -40, 4),
                                 marker(5, -37, 13)};
  std::vector<MarkOpponent> opponents = {opp(9, -30, -2), opp(11, -33, 12), opp(10, -25, 8),
                                         opp(7, -20, -18), opp(8, -15, 0), opp(1, 45, 0)};
  Vec2 ball{-18.0, 22.0};
  std::vector<Vec2> others = {Vec2(-50, 0), Vec2(-10, 10)};
};

using Key = std::tuple<int, int, double, double>;  // marker unum, opponent unum, spot

std::set<Key> keys(const std::vector<Assignment>& a) {
  std::set<Key> k;
  for (const auto& x : a) k.insert({x.marker_unum, x.opponent_unum, x.spot.x(), x.spot.y()});
  return k;
}

TEST(MarkingAssign, OneToOneAndLeavesOutGoalieAndHolder) {
  Picture p;
  p.opponents[0].goalie = false;
  p.opponents[5].goalie = true;  // their goalie, far away anyway
  const int holder = 3;          // #7 on the ball
  p.ball = p.opponents[3].pos;
  const auto a = assign_marks(p.markers, p.opponents, p.ball, holder, p.others);
  ASSERT_EQ(a.size(), 4u);
  std::set<int> markers, marked;
  for (const auto& x : a) {
    EXPECT_TRUE(markers.insert(x.marker_unum).second);
    EXPECT_TRUE(marked.insert(x.opponent_index).second) << "opponent marked twice";
    EXPECT_NE(x.opponent_index, holder);
    EXPECT_NE(x.opponent_unum, 1);
    EXPECT_EQ(p.opponents[static_cast<std::size_t>(x.opponent_index)].unum, x.opponent_unum);
    EXPECT_EQ(p.markers[static_cast<std::size_t>(x.marker_index)].unum, x.marker_unum);
  }
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end(), [](const Assignment& l, const Assignment& r) {
    return l.marker_unum < r.marker_unum;
  }));
}

TEST(MarkingAssign, SameResultForEveryOrderOfTheLists) {
  const Picture p;
  const auto ref = keys(assign_marks(p.markers, p.opponents, p.ball, -1, p.others));
  ASSERT_FALSE(ref.empty());
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    auto ms = p.markers;
    auto os = p.opponents;
    std::shuffle(ms.begin(), ms.end(), rng);
    std::shuffle(os.begin(), os.end(), rng);
    const auto a = assign_marks(ms, os, p.ball, -1, p.others);
    EXPECT_EQ(keys(a), ref) << "trial " << trial;
    for (const auto& x : a)  // indices refer to the lists as given
      EXPECT_EQ(os[static_cast<std::size_t>(x.opponent_index)].unum, x.opponent_unum);
  }
  // Unknown numbers too: the order then comes from the positions.
  auto anon = p.opponents;
  for (auto& o : anon) o.unum = 0;
  const auto ref_anon = keys(assign_marks(p.markers, anon, p.ball, -1, p.others));
  std::reverse(anon.begin(), anon.end());
  EXPECT_EQ(keys(assign_marks(p.markers, anon, p.ball, -1, p.others)), ref_anon);
}

TEST(MarkingAssign, FewerMarkersCoverTheMostDangerous) {
  const Picture p;
  const std::vector<Marker> two = {p.markers[0], p.markers[3]};
  std::vector<std::pair<double, int>> by_danger;
  for (const auto& o : p.opponents)
    if (!o.goalie && o.pos.x() <= 0.0) by_danger.push_back({danger(o, p.ball, p.others), o.unum});
  std::sort(by_danger.rbegin(), by_danger.rend());
  const auto a = assign_marks(two, p.opponents, p.ball, -1, p.others);
  ASSERT_EQ(a.size(), 2u);
  std::set<int> covered;
  for (const auto& x : a) covered.insert(x.opponent_unum);
  EXPECT_EQ(covered, (std::set<int>{by_danger[0].second, by_danger[1].second}));
}

TEST(MarkingAssign, IgnoresTheirHalfStaleAndHarmless) {
  std::vector<MarkOpponent> os = {opp(9, 10, 0), opp(10, -30, 0), opp(11, -25, 5)};
  os[1].age = 100;
  const auto a = assign_marks({marker(2, -40, 0), marker(3, -40, 5)}, os, Vec2(20, 0), -1, {});
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].opponent_unum, 11);
  EXPECT_TRUE(assign_marks({}, os, Vec2(20, 0), -1, {}).empty());
}

TEST(MarkingAssign, LastCyclesMarksAreKeptWhenNearlyAsGood) {
  // Two markers between two attackers: the nearer pairing wins from scratch, but last cycle's
  // crossed pairing costs only 2 m more and is kept (no flip-flop from noise).
  const std::vector<Marker> ms = {marker(2, -40, 0.5), marker(3, -40, -0.5)};
  const std::vector<MarkOpponent> os = {opp(7, -38, 3), opp(9, -38, -3)};
  const Vec2 ball(-20, 25);
  auto pairs = [](const std::vector<Assignment>& a) {
    std::set<std::pair<int, int>> k;
    for (const auto& x : a) k.insert({x.marker_unum, x.opponent_unum});
    return k;
  };
  const auto fresh = assign_marks(ms, os, ball, -1, {});
  EXPECT_EQ(pairs(fresh), (std::set<std::pair<int, int>>{{2, 7}, {3, 9}}));
  std::vector<Assignment> before = fresh;
  before[0].opponent_unum = 9;
  before[1].opponent_unum = 7;
  EXPECT_EQ(pairs(assign_marks(ms, os, ball, -1, {}, {}, before)), (std::set<std::pair<int, int>>{{2, 9}, {3, 7}}));
  // Far worse than last cycle's: changed after all.
  const std::vector<Marker> moved = {marker(2, -38, 6), marker(3, -38, -6)};
  EXPECT_EQ(pairs(assign_marks(moved, os, ball, -1, {}, {}, before)), (std::set<std::pair<int, int>>{{2, 7}, {3, 9}}));
}

TEST(MarkingAssign, AFarSideKeeperMarksOnlyOnHisSide) {
  // The ball at our left byline (y < 0); our right back (keep_side +1) is nearest to their
  // forward on the ball's side, but he keeps the far side: he takes the runner at the far post,
  // and the ball-side forward goes to the other marker, though he is farther from him.
  const Vec2 ball(-50.0, -16.0);
  Marker far_back = marker(5, -44.0, -6.0);
  far_back.keep_side = 1;
  const std::vector<Marker> ms{far_back, marker(7, -30.0, 10.0)};
  const std::vector<MarkOpponent> os{opp(10, -43.0, -8.0), opp(9, -40.0, 8.0)};
  const auto a = assign_marks(ms, os, ball, -1, {});
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].marker_unum, 5);
  EXPECT_EQ(a[0].opponent_unum, 9);
  EXPECT_EQ(a[1].opponent_unum, 10);
  // Without the far side to keep, the nearest takes the nearer man.
  std::vector<Marker> free_ms = ms;
  free_ms[0].keep_side = 0;
  EXPECT_EQ(assign_marks(free_ms, os, ball, -1, {})[0].opponent_unum, 10);
  // Alone with only the ball-side man to mark, he stays in his zone rather than cross.
  const auto alone = assign_marks({far_back}, {opp(10, -43.0, -8.0)}, ball, -1, {});
  EXPECT_TRUE(alone.empty());
}

TEST(MarkingDanger, AnAttackerInOurBoxOutweighsOneInMidfield) {
  const std::vector<Vec2> none;
  const Vec2 ball(-45, -20);
  EXPECT_GT(danger(opp(10, -41, -12), ball, none), 2.5 * danger(opp(4, -13, 14), ball, none));
}

TEST(MarkingDanger, CloserCentralFreeAndOpenIsMoreDangerous) {
  const Vec2 ball(-20, 20);
  const std::vector<Vec2> none;
  EXPECT_GT(danger(opp(9, -38, 0), ball, none), danger(opp(9, -15, 0), ball, none));
  EXPECT_GT(danger(opp(9, -40, 0), ball, none), danger(opp(9, -48, 20), ball, none));
  const std::vector<Vec2> tight = {Vec2(-39, 1)};
  EXPECT_GT(danger(opp(9, -38, 0), ball, none), danger(opp(9, -38, 0), ball, tight));
  // A defender on the pass lane (not near him) lowers only the pass term.
  const std::vector<Vec2> on_lane = {Vec2(-29, 10)};
  const std::vector<Vec2> off_lane = {Vec2(-29, -10)};
  EXPECT_GT(danger(opp(9, -38, 0), ball, off_lane), danger(opp(9, -38, 0), ball, on_lane));
  for (const auto& o : {opp(1, -52, 0), opp(2, 50, 30), opp(3, -30, -30)}) {
    const double d = danger(o, ball, tight);
    EXPECT_GE(d, 0.0);
    EXPECT_LE(d, 1.0);
  }
}

// On the segment a-b (within tol) and its distance from a.
bool on_segment(const Vec2& p, const Vec2& a, const Vec2& b, double tol = 1e-6) {
  return std::fabs(geom::dist(a, p) + geom::dist(p, b) - geom::dist(a, b)) < tol;
}

TEST(MarkingSpot, GoalSideBetweenHimAndGoal) {
  const Vec2 goal(-52.5, 0);
  for (const Vec2& pos : {Vec2(-30, 5), Vec2(-40, 3), Vec2(-20, -20)}) {
    const MarkOpponent o = opp(9, pos.x(), pos.y());
    const Vec2 far_ball(30, 20);  // beyond the lane range: goal side
    const Vec2 s = mark_spot(o, far_ball);
    EXPECT_TRUE(on_segment(s, pos, goal)) << s.transpose();
    const double d = geom::dist(s, pos);
    EXPECT_GE(d, 1.5 - 1e-9);
    EXPECT_LE(d, 2.5 + 1e-9);
    EXPECT_LT(geom::dist(s, goal), geom::dist(pos, goal));
  }
  // Nearer him the closer he is to our goal.
  EXPECT_LT(geom::dist(mark_spot(opp(9, -40, 0), Vec2(30, 0)), Vec2(-40, 0)),
            geom::dist(mark_spot(opp(9, -10, 0), Vec2(30, 0)), Vec2(-10, 0)));
}

// Distance from p to the segment a-b.
double to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return geom::dist(p, a + ab * t);
}

TEST(MarkingSpot, InShootingRangeLeansTowardsTheBallToCutTheCutBack) {
  const Vec2 goal(-52.5, 0);
  // An attacker at the far side of our box, the ball with a winger at the byline: the mark
  // stands between him and both the goal and the ball.
  const Vec2 pos(-44, -7), ball(-50, 18);
  MarkingOptions straight;
  straight.ball_lean = 0.0;
  const Vec2 goal_side = mark_spot(opp(9, pos.x(), pos.y()), ball, straight);
  EXPECT_TRUE(on_segment(goal_side, pos, goal));
  const Vec2 s = mark_spot(opp(9, pos.x(), pos.y()), ball);
  EXPECT_LT(to_segment(s, ball, pos), to_segment(goal_side, ball, pos) - 0.3) << s.transpose();
  EXPECT_LT(geom::dist(s, goal), geom::dist(pos, goal));  // still goal-side of him
  EXPECT_NEAR(geom::dist(s, pos), geom::dist(goal_side, pos), 1e-9);
  // The ball straight behind him (further from goal on the same line): plain goal side.
  const Vec2 behind = mark_spot(opp(9, -40, 0), Vec2(-30, 0));
  EXPECT_TRUE(on_segment(behind, Vec2(-40, 0), goal));
  // The ball beyond the lane range: plain goal side.
  EXPECT_TRUE(on_segment(mark_spot(opp(9, -42, 4), Vec2(10, 30)), Vec2(-42, 4), goal));
}

TEST(MarkingSpot, PassLaneWhenTheBallIsNearAndHeCannotShoot) {
  const Vec2 pos(-20, 10), ball(-5, -5);
  const Vec2 s = mark_spot(opp(9, pos.x(), pos.y()), ball);
  EXPECT_TRUE(on_segment(s, pos, ball)) << s.transpose();
  EXPECT_LT(geom::dist(s, pos), geom::dist(s, ball));
}

TEST(MarkingSpot, ARunnerIsMarkedWhereHeIsGoing) {
  // 0.25 m a cycle after decay towards our goal: about 0.6 m a cycle of running.
  MarkOpponent runner = opp(10, -32, -12);
  runner.vel = Vec2(-0.22, 0.1);
  const Vec2 ahead = run_ahead(runner);
  EXPECT_NEAR(ahead.x(), -32 - 0.22 / 0.4 * 5.0, 1e-9);
  EXPECT_NEAR(ahead.y(), -12 + 0.1 / 0.4 * 5.0, 1e-9);
  const Vec2 ball(-48, 20);
  const Vec2 standing = mark_spot(opp(10, -32, -12), ball);
  const Vec2 running = mark_spot(runner, ball);
  EXPECT_LT(running.x(), standing.x() - 2.0);  // nearer our goal, ahead of his run
  // Jogging sideways or away from our goal: marked where he is.
  MarkOpponent across = opp(10, -32, -12);
  across.vel = Vec2(0.0, -0.25);
  EXPECT_EQ(run_ahead(across), across.pos);
  MarkOpponent away = opp(10, -32, -12);
  away.vel = Vec2(0.3, 0.0);
  EXPECT_EQ(run_ahead(away), away.pos);
  // Never off the pitch.
  MarkOpponent deep = opp(10, -50, -10);
  deep.vel = Vec2(-0.4, 0.1);  // 5 cycles on he would be behind our goal line
  EXPECT_DOUBLE_EQ(run_ahead(deep).x(), -52.5);
}

TEST(MarkingSpot, NeverInsideOurGoalArea) {
  for (const Vec2& pos : {Vec2(-46, 2), Vec2(-45.5, -8), Vec2(-49, 0), Vec2(-51, 8.5), Vec2(-46.8, 0)}) {
    for (const Vec2& ball : {Vec2(-30, 0), Vec2(10, 0), Vec2(-40, 20)}) {
      const Vec2 s = mark_spot(opp(9, pos.x(), pos.y()), ball);
      EXPECT_FALSE(in_our_goal_area(s)) << pos.transpose() << " -> " << s.transpose();
      EXPECT_GE(s.x(), -52.5);
    }
  }
}

}  // namespace
}  // namespace parallax::tactics
