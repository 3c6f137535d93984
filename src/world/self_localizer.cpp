#include "world/self_localizer.h"

#include <cmath>

#include "rcss/landmarks.h"

namespace parallax::world {

using geom::Vec2;

namespace {
// Direction from the player towards a line, when inside the pitch (server frame).
double line_normal_global(char which, const Vec2& server_pos) {
  switch (which) {
    case 'l': return server_pos.x() > -52.5 ? 180.0 : 0.0;
    case 'r': return server_pos.x() < 52.5 ? 0.0 : 180.0;
    case 't': return server_pos.y() > -34.0 ? -90.0 : 90.0;
    default: return server_pos.y() < 34.0 ? 90.0 : -90.0;
  }
}
}  // namespace

std::optional<double> head_from_line(const rcss::SeenLine& line, const Vec2& pos, bool flip) {
  const Vec2 server_pos = flip ? Vec2(-pos) : pos;
  const double n = line_normal_global(line.which, server_pos);
  const double s = line.dir > 0 ? line.dir - 90.0 : line.dir + 90.0;
  double head = n - s;
  if (flip) head += 180.0;
  return geom::normalize_deg(head);
}

std::optional<SelfFix> localize_from_see(const rcss::SeeMsg& see, bool flip,
                                         std::optional<double> head_guess) {
  // Two passes: the line's normal depends on which side of it we stand, so take a rough position
  // first (from the guess, or the field centre), then the head from the line, then the position.
  auto position_for = [&](double head) -> std::optional<Vec2> {
    Vec2 sum(0, 0);
    double wsum = 0;
    for (const auto& lm : see.landmarks) {
      if (!lm.index) continue;
      Vec2 p = rcss::landmark(*lm.index).pos;
      if (flip) p = -p;
      // Nearer flags have smaller absolute error; weight by 1/d^2.
      const double w = 1.0 / std::max(1.0, lm.rel.dist * lm.rel.dist);
      sum += w * (p - geom::polar(lm.rel.dist, head + lm.rel.dir));
      wsum += w;
    }
    if (wsum == 0) return std::nullopt;
    return Vec2(sum / wsum);
  };
  std::optional<double> head = head_guess;
  if (!see.lines.empty()) {
    // Pick the nearest line (the one inside the pitch is the only one seen there).
    const rcss::SeenLine* best = &see.lines.front();
    for (const auto& l : see.lines)
      if (l.dist < best->dist) best = &l;
    const Vec2 rough = head ? position_for(*head).value_or(Vec2(0, 0)) : Vec2(0, 0);
    head = head_from_line(*best, rough, flip);
    if (auto p = position_for(*head)) head = head_from_line(*best, *p, flip);
  }
  if (!head) return std::nullopt;
  const auto pos = position_for(*head);
  if (!pos) return std::nullopt;
  return SelfFix{*pos, *head};
}

}  // namespace parallax::world
