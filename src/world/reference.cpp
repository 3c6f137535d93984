#include "world/reference.h"

#include <cmath>
#include <cstdio>

namespace parallax::world {

ReferenceErrors compare_to_fullstate(const WorldModel& wm, const rcss::FullStateMsg& truth) {
  ReferenceErrors e;
  e.time = truth.time;
  const auto& g = wm.game();
  // Fullstate is server-global; our frame negates both axes on the right side.
  const double s = g.side() == rcss::Side::kRight ? -1.0 : 1.0;
  const Vec2 ball(s * truth.ball_x, s * truth.ball_y);
  if (wm.ball().known()) e.ball = geom::dist(wm.ball().pos, ball);
  double mates = 0, opps = 0, near = 0;
  for (const auto& p : truth.players) {
    const Vec2 at(s * p.x, s * p.y);
    const bool ours = p.side == g.side();
    if (ours && p.unum == g.unum()) {
      e.self = geom::dist(wm.self().pos, at);
      continue;
    }
    const bool near_ball = !ours && geom::dist(at, ball) < kNearBallRange;
    (ours ? e.mates_total : e.opponents_total) += 1;
    if (near_ball) ++e.near_total;
    for (const auto& t : ours ? wm.teammates() : wm.opponents()) {
      if (t.unum != p.unum) continue;
      const double d = geom::dist(t.pos, at);
      if (ours) {
        mates += d;
        ++e.mates_known;
      } else {
        opps += d;
        ++e.opponents_known;
        if (near_ball) near += d, ++e.near_known;
      }
      break;
    }
  }
  e.mates = e.mates_known ? mates / e.mates_known : 0.0;
  e.opponents = e.opponents_known ? opps / e.opponents_known : 0.0;
  e.near_ball = e.near_known ? near / e.near_known : 0.0;
  return e;
}

void ReferenceSummary::add(const ReferenceErrors& e) {
  ++n_;
  self_ += e.self;
  if (e.ball) {
    ++ball_n_;
    ball_ += *e.ball;
    if (*e.ball > 5.0) ++ball_far_;
  }
  mates_ += e.mates * e.mates_known;
  opps_ += e.opponents * e.opponents_known;
  near_ += e.near_ball * e.near_known;
  mates_n_ += e.mates_known;
  opps_n_ += e.opponents_known;
  near_n_ += e.near_known;
  mates_total_ += e.mates_total;
  opps_total_ += e.opponents_total;
  near_total_ += e.near_total;
}

void ReferenceSummary::print(std::ostream& out, const std::string& who) const {
  auto mean = [](double sum, long n) { return n > 0 ? sum / static_cast<double>(n) : 0.0; };
  auto pct = [](long a, long b) { return b > 0 ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "reference %s: cycles %ld self %.3f ball %.3f (>5m %.2f%%) teammates %.3f (known %.1f%%) "
                "opponents %.3f (known %.1f%%) near_ball %.3f (known %.1f%%)",
                who.c_str(), n_, mean(self_, n_), mean(ball_, ball_n_), pct(ball_far_, ball_n_), mean(mates_, mates_n_),
                pct(mates_n_, mates_total_), mean(opps_, opps_n_), pct(opps_n_, opps_total_), mean(near_, near_n_),
                pct(near_n_, near_total_));
  out << buf << "\n";
}

std::string reference_line(const ReferenceErrors& e) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "reference %d self %.3f ball %.3f opponents %.3f near_ball %.3f", e.time, e.self,
                e.ball ? *e.ball : -1.0, e.opponents, e.near_ball);
  return buf;
}

}  // namespace parallax::world
