// The denoiser's motion prior on its own: a player seen standing keeps still, a player whose
// body direction was seen lately is predicted to move along it, and a later sighting still
// decides where the estimate ends up.
#include "world/track_filter.h"

#include <gtest/gtest.h>

namespace parallax::world {
namespace {

// A player seen 10 m straight ahead (global direction 0) from the origin.
Sighting ahead(double dist) {
  Sighting s;
  s.dir = 0;
  s.band = invert_distance(dist, 0.1);
  return s;
}

Motion player(std::optional<double> body, int body_age = 0) {
  Motion m;
  m.decay = 0.4;
  m.rand = 0.1;
  m.body = body;
  m.body_age = body_age;
  return m;
}

TEST(DenoiserPrior, StandingPlayerWithoutBodyStaysPut) {
  auto f = make_filter(Estimator::kDenoiser, ahead(10.0), player(std::nullopt));
  const geom::Vec2 start = f->pos();
  for (int k = 0; k < 3; ++k) f->predict(player(std::nullopt));
  EXPECT_LT((f->pos() - start).norm(), 1e-9);
}

TEST(DenoiserPrior, SeenBodyPushesThePredictionAlongIt) {
  for (double body : {0.0, 90.0, -135.0}) {
    auto f = make_filter(Estimator::kDenoiser, ahead(10.0), player(body));
    const geom::Vec2 start = f->pos();
    for (int k = 0; k < 3; ++k) f->predict(player(body, k));
    const geom::Vec2 moved = f->pos() - start;
    // Three cycles of a player who dashes along his body: well over a few decimetres, and in
    // that direction.
    EXPECT_GT(moved.norm(), 0.3) << body;
    EXPECT_NEAR(geom::angle_diff_deg(geom::dir_deg(moved), body), 0.0, 1.0) << body;
  }
}

TEST(DenoiserPrior, SightingOverridesTheBodyPush) {
  auto f = make_filter(Estimator::kDenoiser, ahead(10.0), player(90.0));
  f->predict(player(90.0, 0));
  // Seen again at the same place: the estimate must be inside the new sighting's region.
  Sighting again = ahead(10.0);
  f->observe(again, player(90.0, 0));
  EXPECT_TRUE(again.region().contains(f->pos()));
}

Motion ball_motion(bool kickable) {
  Motion m;
  m.ball = true;
  m.decay = 0.94;
  m.rand = 0.05;
  m.kickable = kickable;
  return m;
}

// A ball seen at `dist` m in global direction `dir` from the origin, as a close sense or a
// sighting without dist_chg prints it (no velocity).
Sighting ball_at(double dist, double dir) {
  Sighting s;
  s.dir = dir;
  s.dir_halfwidth = 0.5;
  s.band = invert_distance(dist, 0.1);
  return s;
}

// A shot kicked beside the observer: at rest 2.9 m away, next cycle 2.56 m further on, seen
// without a velocity both times. The step it made is its velocity (0.94 of it after the decay),
// and the filter says it knows it; started at rest, the goalie had no shot to save.
TEST(DenoiserBall, AKickSeenWithoutVelocityTakesTheStepsVelocity) {
  const geom::Vec2 p0(2.9, 0.0), p1(2.9, -2.56);
  auto f = make_filter(Estimator::kDenoiser, ball_at(p0.norm(), geom::dir_deg(p0)), ball_motion(true));
  EXPECT_LT(f->vel().norm(), 1e-6);
  f->predict(ball_motion(true));
  f->observe(ball_at(p1.norm(), geom::dir_deg(p1)), ball_motion(true));
  EXPECT_NEAR(f->vel().x(), 0.0, 0.1);
  EXPECT_NEAR(f->vel().y(), -2.56 * 0.94, 0.1);
  EXPECT_LT(f->vel_sigma(), 0.2);  // the world model counts it as measured (kKnownVelSigma)
  // Without a sighting a cycle or two before, it does not.
  auto g = make_filter(Estimator::kDenoiser, ball_at(p0.norm(), geom::dir_deg(p0)), ball_motion(true));
  for (int k = 0; k < 4; ++k) g->predict(ball_motion(true));
  g->observe(ball_at(p1.norm() + 6.0, geom::dir_deg(p1)), ball_motion(true));
  EXPECT_GT(g->vel_sigma(), 0.2);
}

// A pass that runs into us, seen `dist` m ahead coming at `speed` a cycle: it hits us in the
// next step, and the next see shows it (without dist_chg) at `after`, touching us.
std::unique_ptr<TrackFilter> collided_pass(double dist, double speed, const geom::Vec2& after) {
  Sighting first = ball_at(dist, 0.0);
  first.vel = geom::Vec2(-speed, 0.0);
  first.vel_sigma_along = 0.03;
  first.vel_sigma_across = 0.01;
  auto f = make_filter(Estimator::kDenoiser, first, ball_motion(false));
  Motion hit = ball_motion(false);
  hit.collided = true;
  f->predict(hit);
  f->observe(ball_at(after.norm(), geom::dir_deg(after)), ball_motion(true));
  return f;
}

// Seen 1.8 m ahead at 1.6 m a cycle, it is left touching us with -0.1 of its decayed velocity
// (0.15 m a cycle away from us). The estimate keeps that velocity: with the old correlation the
// position's difference from the prediction had turned it back towards us at 0.3-0.5 m a cycle.
TEST(DenoiserBall, ACollisionWithUsKeepsItsReversedVelocity) {
  const auto f = collided_pass(1.8, 1.6, geom::Vec2(0.4, 0.0));
  EXPECT_NEAR(f->vel().x(), -0.1 * 0.94 * -1.6, 0.06);
  EXPECT_NEAR(f->vel().y(), 0.0, 0.06);
  EXPECT_NEAR(f->pos().x(), 0.4, 0.1);
}

// A harder pass (seen 3.0 m ahead at 2.8 m a cycle) pushed off to our side (we were stepping
// across its path): the prediction has no weight where it is seen, and the filter resets.
// Taken for a kick, the reset had given it the step it made before the collision (3.0 m a cycle
// towards us); it keeps the reversed velocity.
TEST(DenoiserBall, ACollisionOffThePredictedPathIsNotTakenForAKick) {
  const auto f = collided_pass(3.0, 2.8, geom::Vec2(-0.2, -0.33));
  EXPECT_NEAR(f->vel().x(), -0.1 * 0.94 * -2.8, 0.1);
  EXPECT_NEAR(f->vel().y(), 0.0, 0.1);
}

}  // namespace
}  // namespace parallax::world
