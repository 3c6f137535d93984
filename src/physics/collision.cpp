// Collision resolution; see collision.h.
#include "physics/collision.h"

#include <cmath>

namespace parallax::physics {

namespace {

constexpr double kEps = 1e-10;

// Symmetric separation about the midpoint, as far as the sum of the radii.
void separate(const Body& a, const Body& b, Vec2& apos, Vec2& bpos) {
  const Vec2 mid = (a.pos + b.pos) / 2.0;
  Vec2 ma = a.pos - mid, mb = b.pos - mid;
  const double half = (a.radius + b.radius) / 2.0 + kEps;
  if (ma.norm() < kEps && mb.norm() < kEps) {
    ma = Vec2(half, 0.0);  // the server picks a random angle; any fixed one is as good a guess
    mb = Vec2(-half, 0.0);
  } else {
    ma = ma.normalized() * half;
    mb = mb.normalized() * half;
  }
  const double need2 = std::pow(a.radius + b.radius, 2);
  apos = mid + ma;
  bpos = mid + mb;
  for (int i = 0; i < 10 && (apos - bpos).squaredNorm() < need2; ++i) {
    ma *= 1.0001;
    mb *= 1.0001;
    apos = mid + ma;
    bpos = mid + mb;
  }
}

}  // namespace

bool resolve_collisions(std::vector<Body>& bodies, bool play_on) {
  const std::size_t n = bodies.size();
  std::vector<Vec2> sum(n);
  std::vector<int> count(n);
  bool any = false;
  for (int round = 0; round < 10; ++round) {
    bool col = false;
    std::fill(sum.begin(), sum.end(), Vec2::Zero());
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        Body& a = bodies[i];
        Body& b = bodies[j];
        if (a.is_ball && b.is_ball) continue;
        if ((a.pos - b.pos).squaredNorm() >= std::pow(a.radius + b.radius, 2)) continue;
        col = true;
        a.collided = b.collided = true;
        Vec2 apos, bpos;
        if (!play_on && (a.is_ball || b.is_ball)) {
          // outside play_on the ball stays and the player is moved off it
          Body& ball = a.is_ball ? a : b;
          Body& pl = a.is_ball ? b : a;
          Vec2 dir = pl.pos - ball.pos;
          dir = dir.norm() < kEps ? Vec2(1.0, 0.0) : dir.normalized();
          const Vec2 ppos = ball.pos + dir * (ball.radius + pl.radius + kEps);
          apos = a.is_ball ? ball.pos : ppos;
          bpos = a.is_ball ? ppos : ball.pos;
        } else {
          separate(a, b, apos, bpos);
        }
        sum[i] += apos;
        ++count[i];
        sum[j] += bpos;
        ++count[j];
      }
    }
    for (std::size_t i = 0; i < n; ++i)
      if (count[i] > 0) bodies[i].pos = sum[i] / count[i];
    any = any || col;
    if (!col) break;
  }
  for (Body& b : bodies)
    if (b.collided) b.vel = collided_velocity(b.vel);
  return any;
}

}  // namespace parallax::physics
