#include "coach/type_choice.h"

#include <algorithm>
#include <cmath>

namespace parallax::coach {

using tactics::FormationSet;

TypeRating rate_type(const rcss::ServerParams& sp, const rcss::PlayerType& t) {
  TypeRating r;
  r.id = t.id;
  r.speed = t.real_speed_max(sp);
  const double accel = sp.max_dash_power * t.dash_power_rate * t.effort_max;
  double v = 0.0;  // the velocity a step starts from (after the last step's decay)
  int k = 0;
  while (k < 50) {
    ++k;
    const double step = std::min(v + accel, t.player_speed_max);  // the distance this step moves
    if (step >= 0.95 * r.speed) break;
    v = step * t.player_decay;
  }
  r.accel_cycles = k;
  // Holding top speed: the velocity after decay, r.speed * decay, needs r.speed * (1 - decay)
  // of acceleration every cycle.
  const double hold = std::min(sp.max_dash_power, r.speed * (1.0 - t.player_decay) / (t.dash_power_rate * t.effort_max));
  r.drain = hold - t.stamina_inc_max;
  r.kickable = t.kickable_area(sp);
  return r;
}

RoleNeed role_need(const FormationSet& formations, int unum) {
  const auto role = formations.role(unum);
  const double y = std::fabs(formations.get(tactics::Shape::kNormal).position(unum, geom::Vec2::Zero()).y());
  switch (role) {
    case tactics::Role::kGoalie: return RoleNeed::kGoalie;
    case tactics::Role::kForward: return RoleNeed::kForward;
    case tactics::Role::kDefender: return y > 10.0 ? RoleNeed::kWide : RoleNeed::kCentralDefender;
    case tactics::Role::kMidfielder: return y > 10.0 ? RoleNeed::kWide : RoleNeed::kCentralMidfielder;
    case tactics::Role::kUnknown: break;
  }
  return RoleNeed::kCentralMidfielder;
}

double type_score(RoleNeed need, const TypeRating& r, const std::vector<TypeRating>& all) {
  auto scaled = [&](auto get, bool higher_better) {
    double lo = 1e18, hi = -1e18;
    for (const auto& x : all) lo = std::min(lo, get(x)), hi = std::max(hi, get(x));
    if (hi - lo < 1e-9) return 0.5;
    const double u = (get(r) - lo) / (hi - lo);
    return higher_better ? u : 1.0 - u;
  };
  const double speed = scaled([](const TypeRating& x) { return x.speed; }, true);
  const double accel = scaled([](const TypeRating& x) { return x.accel_cycles; }, false);
  const double stamina = scaled([](const TypeRating& x) { return x.drain; }, false);
  const double control = scaled([](const TypeRating& x) { return x.kickable; }, true);
  switch (need) {
    case RoleNeed::kCentralDefender: return 0.7 * speed + 0.2 * accel + 0.1 * stamina;
    case RoleNeed::kForward: return 0.6 * speed + 0.15 * accel + 0.1 * stamina + 0.15 * control;
    case RoleNeed::kWide: return 0.55 * speed + 0.15 * accel + 0.3 * stamina;
    case RoleNeed::kCentralMidfielder: return 0.5 * speed + 0.15 * accel + 0.35 * stamina;
    case RoleNeed::kGoalie: break;
  }
  return 0.0;
}

bool TypeLimits::allows(int unum, int type) const {
  if (unum < 1 || unum > 11 || type < 0) return false;
  if (after_kick_off) {
    if (subs_left <= 0) return false;
    const int uses = type < static_cast<int>(used.size()) ? used[static_cast<std::size_t>(type)] : 0;
    if (uses > 0 && !(type == 0 && allow_mult_default_type) && uses >= pt_max) return false;
  }
  if (type == 0 && allow_mult_default_type) return true;
  int count = 0;
  for (int u = 1; u <= 11; ++u)
    if (u != unum && on_field[static_cast<std::size_t>(u)] == type) ++count;
  return count < pt_max;
}

void TypeLimits::apply(const TypeChange& c) {
  on_field[static_cast<std::size_t>(c.unum)] = c.type;
  if (after_kick_off) {
    --subs_left;
    if (static_cast<int>(used.size()) <= c.type) used.resize(static_cast<std::size_t>(c.type) + 1, 0);
    ++used[static_cast<std::size_t>(c.type)];
  }
}

namespace {

// The players in the order they choose: central defenders, forwards, wide players, central
// midfielders; by number within a group.
std::vector<int> choosing_order(const FormationSet& formations, int goalie_unum) {
  std::vector<int> order;
  for (RoleNeed need : {RoleNeed::kCentralDefender, RoleNeed::kForward, RoleNeed::kWide, RoleNeed::kCentralMidfielder})
    for (int u = 1; u <= 11; ++u)
      if (u != goalie_unum && role_need(formations, u) == need) order.push_back(u);
  return order;
}

std::optional<int> best_type(const rcss::ServerParams& sp, const std::vector<rcss::PlayerType>& types,
                             const FormationSet& formations, int unum, const TypeLimits& limits, bool skip_default) {
  std::vector<TypeRating> all;
  for (const auto& t : types) all.push_back(rate_type(sp, t));
  const RoleNeed need = role_need(formations, unum);
  std::optional<int> best;
  double best_score = -1e18;
  for (const auto& r : all) {
    if (skip_default && r.id == 0) continue;
    if (!limits.allows(unum, r.id)) continue;
    const double s = type_score(need, r, all);
    if (s > best_score + 1e-12) best_score = s, best = r.id;
  }
  return best;
}

}  // namespace

std::vector<TypeChange> initial_types(const rcss::ServerParams& sp, const std::vector<rcss::PlayerType>& types,
                                      const FormationSet& formations, int goalie_unum, TypeLimits limits) {
  std::vector<TypeChange> out;
  // Everybody gives up his type first (on paper), so the choice is free of the server's
  // provisional assignment; then the goalie takes type 0 and the others choose.
  const std::array<int, 12> before = limits.on_field;
  limits.on_field.fill(-1);
  limits.on_field[static_cast<std::size_t>(goalie_unum)] = 0;
  for (int u : choosing_order(formations, goalie_unum)) {
    const auto t = best_type(sp, types, formations, u, limits, !limits.allow_mult_default_type);
    if (!t) continue;
    limits.on_field[static_cast<std::size_t>(u)] = *t;
  }
  for (int u = 1; u <= 11; ++u) {
    const int t = limits.on_field[static_cast<std::size_t>(u)];
    if (t >= 0 && t != before[static_cast<std::size_t>(u)]) out.push_back({u, t});
  }
  return out;
}

std::optional<TypeChange> substitute(const rcss::ServerParams& sp, const std::vector<rcss::PlayerType>& types,
                                     const FormationSet& formations, int unum, const TypeLimits& limits) {
  const auto t = best_type(sp, types, formations, unum, limits, false);
  if (!t) return std::nullopt;
  return TypeChange{unum, *t};
}

}  // namespace parallax::coach
