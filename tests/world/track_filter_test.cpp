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

}  // namespace
}  // namespace parallax::world
