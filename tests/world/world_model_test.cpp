// World-model behaviour on hand-made messages: no crash on odd input, localisation from flags,
// tracks created from sightings, the view cone pushing unseen objects out, both estimators.
#include "world/world_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rcss/landmarks.h"
#include "rcss/parser.h"

namespace parallax::world {
namespace {

rcss::Message parse(const std::string& s) {
  auto r = rcss::parse_message(s);
  EXPECT_TRUE(r.message.has_value()) << s << ": " << r.warning;
  return *r.message;
}

// A see from (x, y) facing `head` degrees (server frame, left side), printed as the server would
// (no focus), for the flags and one ball at `ball`.
std::string make_see(int t, const geom::Vec2& me, double head, const geom::Vec2& ball) {
  std::string s = "(see " + std::to_string(t);
  auto rel = [&](const geom::Vec2& p, double q, double& d, double& dir) {
    const geom::Vec2 r = p - me;
    const double td = r.norm();
    d = printed_distance(td, td, q);
    dir = std::rint(geom::normalize_deg(geom::dir_deg(r) - head));
  };
  for (int i = 0; i < rcss::landmark_count(); ++i) {
    const auto& lm = rcss::landmark(i);
    double d, dir;
    rel(lm.pos, 0.01, d, dir);
    if (std::fabs(dir) > 30) continue;
    char buf[128];
    std::snprintf(buf, sizeof buf, " ((%s) %.1f %.0f)", lm.name.c_str(), d, dir);
    s += buf;
  }
  double d, dir;
  rel(ball, 0.1, d, dir);
  char buf[64];
  std::snprintf(buf, sizeof buf, " ((b) %.1f %.0f)", d, dir);
  s += buf;
  // The right goal line straight ahead (facing +x from inside the pitch).
  const double dist_line = printed_distance((52.5 - me.x()) / std::cos(head * geom::kDeg2Rad),
                                            (52.5 - me.x()) / std::cos(head * geom::kDeg2Rad), 0.01);
  const double ldir = std::rint(head > 0 ? -90 + head : 90 + head);
  std::snprintf(buf, sizeof buf, " ((l r) %.1f %.0f))", dist_line, -ldir);
  s += buf;
  return s;
}

const char* kSb =
    "(sense_body %d (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
    "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
    "(change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) "
    "(count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) "
    "(focus_point 0 0))";

std::string sb(int t) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, kSb, t);
  return buf;
}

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

TEST(WorldModel, CopiesAreIndependent) {
  WorldModel a("Parallax");
  a.on_message(parse("(init l 7 play_on)"));
  a.on_message(parse(sb(1)));
  a.on_message(parse(make_see(1, geom::Vec2(0, 0), 0.0, geom::Vec2(10, 0))));
  WorldModel b = a;
  b.hear_ball(geom::Vec2(-30, 0), 0.1);
  EXPECT_LT(geom::dist(a.ball().pos, geom::Vec2(10, 0)), 1.0);
  EXPECT_LT(b.ball().pos.x(), 0.0);
}

}  // namespace
}  // namespace parallax::world
