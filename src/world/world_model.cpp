#include "world/world_model.h"

#include <algorithm>
#include <cmath>

#include "rcss/sexp.h"
#include "world/self_localizer.h"

namespace parallax::world {

using geom::polar;
using geom::Vec2;

void WorldModel::on_message(const rcss::Message& msg) {
  const bool mode_changed = game_.on_message(msg);
  if (auto* init = std::get_if<rcss::InitMsg>(&msg)) {
    (void)init;
    self_ = SelfState{};
  } else if (auto* sb = std::get_if<rcss::SenseBodyMsg>(&msg)) {
    on_sense_body(*sb);
  } else if (auto* see = std::get_if<rcss::SeeMsg>(&msg)) {
    on_see(*see);
  }
  if (mode_changed && game_.play_mode().kind == rcss::PlayModeKind::kBeforeKickOff) {
    // Before a kick-off the referee may have moved everyone: forget tracked velocities.
    ball_.vel = Vec2(0, 0);
  }
}

void WorldModel::on_commands_sent(const std::vector<rcss::Command>& cmds) {
  turned_ = false;
  for (const auto& c : cmds) {
    if (c.kind != rcss::CommandKind::kTurn) continue;
    const auto e = rcss::read_sexp(c.text);
    if (e.value && e.value->items.size() == 2) {
      if (auto m = e.value->items[1].number()) {
        last_turn_moment_ = *m;
        turned_ = true;
      }
    }
  }
}

void WorldModel::on_sense_body(const rcss::SenseBodyMsg& sb) {
  const auto& type = game_.self_type();
  // Body: last known body plus the expected effect of the turn we sent (noise-free mean).
  if (turned_) {
    const double speed = self_.vel.norm();
    self_.body = geom::normalize_deg(self_.body +
                                     last_turn_moment_ / (1.0 + type.inertia_moment * speed));
    turned_ = false;
  }
  self_.neck = sb.head_angle;
  self_.stamina = sb.stamina;
  self_.effort = sb.effort;
  self_.capacity = sb.capacity;
  // sense_body speed is the velocity after this step's decay; the move of this step was v/decay.
  self_.vel = polar(sb.speed_amount, self_.head() + sb.speed_dir);
  if (game_.play_mode().kind != rcss::PlayModeKind::kBeforeKickOff && type.player_decay > 0)
    self_.pos += self_.vel / type.player_decay;
  ++self_.pos_age;
  // Unseen objects move on.
  if (ball_.known()) {
    ball_.pos += ball_.vel;
    ball_.vel *= game_.server().ball_decay;
    ++ball_.age;
    ++ball_.vel_age;
  }
  for (auto* list : {&teammates_, &opponents_}) {
    for (auto& p : *list) {
      p.pos += p.vel;
      p.vel *= type.player_decay;
      ++p.age;
    }
    list->erase(std::remove_if(list->begin(), list->end(),
                               [](const PlayerState& p) { return p.age > 30; }),
                list->end());
  }
}

Vec2 WorldModel::relative_velocity(const rcss::Polar& rel) const {
  // dist_chg along the line of sight, dir_chg (deg/cycle) across it.
  const Vec2 local(*rel.dist_chg, *rel.dir_chg * geom::kDeg2Rad * rel.dist);
  return geom::rotate(local, self_.head() + rel.dir);
}

void WorldModel::on_see(const rcss::SeeMsg& see) {
  std::optional<double> guess;
  if (self_.localized) guess = self_.head();
  if (auto fix = localize_from_see(see, flip(), guess)) {
    self_.pos = fix->pos;
    self_.body = geom::normalize_deg(fix->head - self_.neck);
    self_.localized = true;
    self_.pos_age = 0;
  }
  last_see_time_ = see.time;
  last_see_cycle_ = game_.cycles_sensed();
  if (!self_.localized) return;
  update_ball(see);
  update_players(see);
}

void WorldModel::update_ball(const rcss::SeeMsg& see) {
  if (!see.ball) return;
  const auto& rel = see.ball->rel;
  const Vec2 pos = self_.pos + polar(rel.dist, self_.head() + rel.dir);
  if (rel.dist_chg && rel.dir_chg) {
    ball_.vel = relative_velocity(rel) + self_.vel;
    ball_.vel_age = 0;
  } else if (ball_.age >= 1 && ball_.age <= 3) {
    // No velocity printed (far ball): difference of the last two sightings, decayed once.
    ball_.vel = (pos - ball_.seen_pos) / ball_.age * game_.server().ball_decay;
    ball_.vel_age = 0;
  }
  ball_.seen_pos = pos;
  ball_.pos = pos;
  ball_.age = 0;
  ball_.seen_dist = rel.dist;
}

void WorldModel::update_players(const rcss::SeeMsg& see) {
  for (auto* list : {&teammates_, &opponents_})
    for (auto& p : *list) p.kicking = p.tackling = false;
  for (const auto& sp : see.players) {
    if (!sp.team) continue;  // team unknown: only close (P) sightings, ignored for now
    const bool mate = *sp.team == game_.team_name();
    auto& list = mate ? teammates_ : opponents_;
    const Vec2 pos = self_.pos + polar(sp.rel.dist, self_.head() + sp.rel.dir);
    PlayerState* track = nullptr;
    if (sp.unum) {
      for (auto& p : list)
        if (p.unum == *sp.unum) track = &p;
      // An anonymous track close by is probably the same player.
      if (!track) {
        for (auto& p : list)
          if (p.unum == 0 && geom::dist(p.pos, pos) < 3.0) track = &p;
      }
    } else {
      double best = 4.0;
      for (auto& p : list) {
        if (p.age == 0) continue;
        const double d = geom::dist(p.pos, pos);
        if (d < best) {
          best = d;
          track = &p;
        }
      }
    }
    if (mate && sp.unum && *sp.unum == game_.unum()) continue;
    if (!track) {
      list.push_back(PlayerState{});
      track = &list.back();
      track->teammate = mate;
    }
    if (sp.unum) track->unum = *sp.unum;
    track->goalie = track->goalie || sp.goalie;
    if (sp.rel.dist_chg && sp.rel.dir_chg) track->vel = relative_velocity(sp.rel) + self_.vel;
    else if (track->age > 0 && track->age < 4) track->vel = (pos - track->pos) / (track->age + 1.0);
    if (sp.body_dir) track->body = geom::normalize_deg(self_.head() + *sp.body_dir);
    track->pos = pos;
    track->age = 0;
    track->kicking = sp.kicking;
    track->tackling = sp.tackling;
  }
}

bool WorldModel::ball_kickable() const {
  if (!ball_.known() || ball_.age > 3) return false;
  const auto& type = game_.self_type();
  return geom::dist(ball_.pos, self_.pos) < type.kickable_area(game_.server()) - 0.05;
}

}  // namespace parallax::world
