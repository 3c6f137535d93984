// World-model behaviour on hand-made messages: no crash on odd input, localisation from flags,
// tracks created from sightings, the view cone pushing unseen objects out, both estimators.
#include "world/world_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "physics/ball_model.h"
#include "support/server_messages.h"

namespace parallax::world {
namespace {

using test::make_see;
using test::parse;
using test::sb;


TEST(WorldModel, OddInputsNeverCrash) {
  for (auto e : {Estimator::kBaseline, Estimator::kDenoiser}) {
    WorldModel wm("Parallax", WorldModelConfig{e});
    wm.on_message(parse("(see 0)"));
    wm.on_message(parse(sb(1)));
    wm.on_message(parse("(see 1 ((b) 5 10) ((p) 3 3))"));
    wm.on_message(parse("(see 1 ((f c) 0 0) ((p \"X\" 3) 0 0 0 0 0 0))"));
    wm.on_commands_sent({});
    wm.hear_ball(geom::Vec2(std::nan(""), 0), 1.0);
    wm.hear_player(true, 99, geom::Vec2(0, 0), 1.0);
    EXPECT_FALSE(wm.ball_kickable());
    EXPECT_TRUE(std::isfinite(wm.self().pos.x()));
  }
}

TEST(WorldModel, LocalisesFromFlagsAndTracksTheBall) {
  const geom::Vec2 me(10.3, -5.2), ball(20.0, -3.0);
  for (auto e : {Estimator::kBaseline, Estimator::kDenoiser}) {
    WorldModel wm("Parallax", WorldModelConfig{e});
    wm.on_message(parse("(init l 7 play_on)"));
    for (int t = 1; t <= 5; ++t) {
      wm.on_message(parse(sb(t)));
      wm.on_message(parse(make_see(t, me, 0.0, ball)));
    }
    ASSERT_TRUE(wm.self().localized);
    EXPECT_LT(geom::dist(wm.self().pos, me), 0.2);
    EXPECT_NEAR(wm.self().head(), 0.0, 0.6);
    ASSERT_TRUE(wm.ball().known());
    EXPECT_EQ(wm.ball().age, 0);
    EXPECT_LT(geom::dist(wm.ball().pos, ball), 0.6);
    EXPECT_FALSE(wm.ball_region().empty());
  }
}

TEST(WorldModel, DenoiserSharpensAStillBallOverSightings) {
  const geom::Vec2 me(0.0, 0.0), ball(14.37, 2.11);
  WorldModel b0("Parallax", WorldModelConfig{Estimator::kBaseline});
  WorldModel dn("Parallax", WorldModelConfig{Estimator::kDenoiser});
  for (auto* wm : {&b0, &dn}) {
    wm->on_message(parse("(init l 7 play_on)"));
    for (int t = 1; t <= 20; ++t) {
      // The observer steps along the line of sight so that the bands differ between sightings.
      wm->on_message(parse(sb(t)));
      wm->on_message(parse(make_see(t, me + geom::Vec2(0.37 * (t % 7), 0.0), 0.0, ball)));
    }
  }
  EXPECT_LE(geom::dist(dn.ball().pos, ball), geom::dist(b0.ball().pos, ball) + 0.02);
  EXPECT_LT(dn.ball().pos_sigma, 0.3);
}

TEST(WorldModel, UnseenBallInsideTheViewConeIsMovedOut) {
  const geom::Vec2 me(0.0, 0.0);
  WorldModel wm("Parallax");
  wm.on_message(parse("(init l 7 play_on)"));
  wm.on_message(parse(sb(1)));
  wm.on_message(parse(make_see(1, me, 0.0, geom::Vec2(10, 0))));
  // Next see: same view, but no ball printed.
  wm.on_message(parse(sb(2)));
  std::string s = make_see(2, me, 0.0, geom::Vec2(10, 0));
  const auto pos = s.find(" ((b)");
  s.erase(pos, s.find(')', s.find(')', pos) + 1) - pos + 1);
  wm.on_message(parse(s));
  const geom::Vec2 rel = wm.ball().pos - wm.self().pos;
  EXPECT_GT(std::fabs(geom::normalize_deg(geom::dir_deg(rel) - wm.self().head())), 59.0);
}

// Four cycles of play, each with a see of the flags and the ball from `me`, no commands.
WorldModel seen_for_four_cycles(Estimator e, const geom::Vec2& me, const geom::Vec2& ball) {
  WorldModel wm("Parallax", WorldModelConfig{e});
  wm.on_message(parse("(init l 7 play_on)"));
  for (int t = 1; t <= 4; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me, 0.0, ball)));
    wm.on_commands_sent({});
  }
  return wm;
}

TEST(WorldModel, OurOwnKickMovesTheBallEstimateBeforeItIsSeenAgain) {
  // The ball at rest 0.6 m ahead; we kick it (100, 0) and the next cycle brings no see: the
  // estimate has the kick's velocity (rcssserver: accel = power * kick rate along the body,
  // then the step and the decay), not a ball still at our feet.
  const geom::Vec2 me(0.0, 0.0), ball(0.6, 0.0);
  for (auto e : {Estimator::kBaseline, Estimator::kDenoiser}) {
    WorldModel wm = seen_for_four_cycles(e, me, ball);
    ASSERT_TRUE(wm.ball_kickable());
    const auto& sp = wm.game().server();
    physics::PlayerState self;
    self.pos = wm.self().pos;
    self.body = wm.self().body;
    const geom::Vec2 accel = physics::kick_accel(sp, wm.game().self_type(), self,
                                                 physics::BallState{wm.ball().pos, wm.ball().vel}, 100.0, 0.0);
    ASSERT_GT(accel.norm(), 1.0);
    const geom::Vec2 before = wm.ball().pos;
    wm.on_commands_sent({rcss::cmd::kick(100, 0)});
    wm.on_message(parse(test::sb_kicks(5, 1)));  // the server carried it out
    EXPECT_NEAR(wm.ball().vel.x(), accel.x() * sp.ball_decay, 0.1) << static_cast<int>(e);
    EXPECT_NEAR(wm.ball().pos.x(), before.x() + accel.x(), 0.15) << static_cast<int>(e);
    EXPECT_FALSE(wm.ball_kickable());
    EXPECT_FALSE(wm.kick_failed());
  }
}

TEST(WorldModel, AKickTheServerRefusedNeitherMovesTheBallNorLeavesItKickable) {
  // We believe the ball 0.9 m ahead and kick; the next sense_body's kick count has not risen, so
  // the ball was out of our reach: the estimate keeps its place (no push), and it is not taken
  // for kickable again until a see shows it.
  const geom::Vec2 me(0.0, 0.0), ball(0.9, 0.0);
  for (auto e : {Estimator::kBaseline, Estimator::kDenoiser}) {
    WorldModel wm = seen_for_four_cycles(e, me, ball);
    ASSERT_TRUE(wm.ball_kickable());
    const geom::Vec2 before = wm.ball().pos;
    wm.on_commands_sent({rcss::cmd::kick(100, 0)});
    wm.on_message(parse(sb(5)));  // kick count still 0
    EXPECT_TRUE(wm.kick_failed()) << static_cast<int>(e);
    EXPECT_NEAR(wm.ball().pos.x(), before.x(), 0.05) << static_cast<int>(e);
    EXPECT_FALSE(wm.ball_kickable()) << static_cast<int>(e);
    // A second kick at the same estimate is not chosen; no see yet, no kick sent: still refused.
    wm.on_commands_sent({});
    wm.on_message(parse(sb(6)));
    EXPECT_FALSE(wm.ball_kickable()) << static_cast<int>(e);
    // The ball seen at our feet again: kickable.
    wm.on_message(parse(make_see(6, me, 0.0, ball)));
    EXPECT_FALSE(wm.kick_failed()) << static_cast<int>(e);
    EXPECT_TRUE(wm.ball_kickable()) << static_cast<int>(e);
  }
}

TEST(WorldModel, AReportOfTheBallBeforeOurOwnTouchDoesNotUndoIt) {
  // We kick the ball from our feet; in the same cycle a teammate's say arrives with the ball as
  // he saw it before our kick (where our estimate now puts it, but at rest). He could not know
  // of the kick: the estimate keeps the kick's velocity. (Fused, a teammate's report of a pass
  // coming at us had undone the collision that stopped it at our feet.)
  const geom::Vec2 me(0.0, 0.0), ball(0.6, 0.0);
  for (auto e : {Estimator::kBaseline, Estimator::kDenoiser}) {
    WorldModel wm = seen_for_four_cycles(e, me, ball);
    ASSERT_TRUE(wm.ball_kickable());
    wm.on_commands_sent({rcss::cmd::kick(100, 0)});
    wm.on_message(parse(test::sb_kicks(5, 1)));
    const geom::Vec2 kicked_vel = wm.ball().vel, kicked_pos = wm.ball().pos;
    ASSERT_GT(kicked_vel.norm(), 1.0);
    wm.hear_ball(kicked_pos, 0.3, geom::Vec2(0.0, 0.0));
    EXPECT_NEAR(wm.ball().vel.x(), kicked_vel.x(), 0.05) << static_cast<int>(e);
    // A cycle later (no touch of ours in that step) the same report is taken in.
    wm.on_commands_sent({});
    wm.on_message(parse(test::sb_kicks(6, 1)));
    const double before = wm.ball().vel.x();
    wm.hear_ball(wm.ball().pos, 0.3, geom::Vec2(0.0, 0.0));
    if (e == Estimator::kDenoiser) {
      EXPECT_LT(wm.ball().vel.x(), before - 0.1);
    }
  }
}

TEST(WorldModel, CopiesAreIndependent) {
  WorldModel a("Parallax");
  a.on_message(parse("(init l 7 play_on)"));
  a.on_message(parse(sb(1)));
  a.on_message(parse(make_see(1, geom::Vec2(0, 0), 0.0, geom::Vec2(10, 0))));
  WorldModel b = a;
  b.on_message(parse(sb(2)));
  b.on_message(parse(sb(3)));  // not seen for two cycles: a report far away is taken
  b.hear_ball(geom::Vec2(-30, 0), 0.1);
  EXPECT_LT(geom::dist(a.ball().pos, geom::Vec2(10, 0)), 1.0);
  EXPECT_LT(b.ball().pos.x(), 0.0);
}

}  // namespace
}  // namespace parallax::world

namespace parallax::world {
namespace {

// With a v18 focus point the server quantises flags against it too (visualsenderplayer.cpp,
// calcNoisyDistLandmark). The flag region that knows the focus holds the true position at every
// pose; the one that ignores it misses it at some, and the world model that reads the focus
// from sense_body localises as well as without a focus.
TEST(WorldModel, FlagsSeenWithAFocusPointLocaliseWithIt) {
  const geom::Vec2 focus_head(geom::polar(25.0, 10.0));  // head frame, head = 0
  int missed_without = 0, poses = 0;
  for (double x = -40; x <= 30; x += 7.3) {
    for (double y = -25; y <= 25; y += 8.1) {
      const geom::Vec2 me(x, y), ball(x + 10, y);
      const geom::Vec2 focus = me + focus_head;
      const auto see = std::get<rcss::SeeMsg>(parse(make_see(1, me, 0.0, ball, &focus)));
      const auto with = flag_region(see, false, 0.0, 0.5, focus_head);
      ASSERT_FALSE(with.empty()) << x << " " << y;
      EXPECT_TRUE(with.contains(me)) << x << " " << y;
      const auto without = flag_region(see, false, 0.0, 0.5);
      missed_without += without.empty() || !without.contains(me);
      ++poses;
    }
  }
  EXPECT_GT(missed_without, 0) << poses;

  const geom::Vec2 me(10.3, -5.2), ball(20.0, -3.0);
  WorldModel wm("Parallax");
  wm.on_message(parse("(init l 7 play_on)"));
  const geom::Vec2 focus = me + focus_head;
  for (int t = 1; t <= 5; ++t) {
    wm.on_message(parse(test::sb_focus(t, 25.0, 10.0)));
    wm.on_message(parse(make_see(t, me, 0.0, ball, &focus)));
  }
  ASSERT_TRUE(wm.self().localized);
  EXPECT_NEAR(wm.self().focus_dist, 25.0, 1e-9);
  EXPECT_LT(geom::dist(wm.self().pos, me), 0.2);
  EXPECT_LT(geom::dist(wm.ball().pos, ball), 0.6);
}

}  // namespace
}  // namespace parallax::world

namespace parallax::world {
namespace {

// A ball estimate beside us with a large error (unseen for a while, looking away) that the sense
// radius does not confirm is moved out of it: the ball is always sensed within visible_distance.
TEST(WorldModel, UnsensedBallBesideUsIsMovedOutOfTheSenseRadius) {
  const geom::Vec2 me(0.0, 0.0), ball(1.0, 0.5);
  WorldModel wm("Parallax");
  wm.on_message(parse("(init l 7 play_on)"));
  wm.on_message(parse(test::sb(1)));
  wm.on_message(parse(make_see(1, me, 0.0, ball)));
  // Twenty cycles without seeing or sensing it, then a see of the flags only: its error is
  // metres by now, but it is not within 3 m.
  for (int t = 2; t <= 20; ++t) wm.on_message(parse(test::sb(t)));
  ASSERT_GT(wm.ball().pos_sigma, 1.0);
  ASSERT_LT(geom::dist(wm.ball().pos, me), 2.8);
  wm.on_message(parse(test::sb(21)));
  wm.on_message(parse(make_see(21, me, 0.0, ball, nullptr, false)));
  EXPECT_GE(geom::dist(wm.ball().pos, wm.self().pos), 3.0);
}

}  // namespace
}  // namespace parallax::world
