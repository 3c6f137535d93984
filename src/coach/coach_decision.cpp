#include "coach/coach_decision.h"

#include <algorithm>

namespace parallax::coach {

using rcss::PlayModeKind;

TypeLimits CoachDecision::limits(const world::GameState& game) const {
  TypeLimits l;
  const auto& pp = game.player_params();
  l.pt_max = pp.pt_max;
  l.allow_mult_default_type = pp.allow_mult_default_type;
  l.after_kick_off = kicked_off_;
  l.used = used_;
  l.subs_left = pp.subs_max - subs_made_;
  // Before the first kick-off nobody holds a type yet as far as the limits go (rcssserver
  // team.cpp: new players count as type -1 until the kick-off's assignment).
  for (int u = 1; u <= 11; ++u) l.on_field[static_cast<std::size_t>(u)] = kicked_off_ ? game.our_type_id(u) : -1;
  return l;
}

std::vector<rcss::Command> CoachDecision::send(const std::vector<TypeChange>& changes, const world::GameState& game,
                                               const char* why) {
  std::vector<rcss::Command> out;
  for (const auto& c : changes) {
    out.push_back(rcss::cmd::coach_change_player_type(c.unum, c.type));
    const TypeRating r = rate_type(game.server(), game.player_type(c.type));
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s time %d player %d type %d (speed %.3f, accel %.0f cycles, drain %.1f, kickable %.3f)", why,
                  time_, c.unum, c.type, r.speed, r.accel_cycles, r.drain, r.kickable);
    events_.push_back(buf);
    ++changes_sent_;
  }
  return out;
}

std::vector<rcss::Command> CoachDecision::on_message(const rcss::Message& msg, const world::GameState& game) {
  if (const auto* pt = std::get_if<rcss::PlayerTypeMsg>(&msg)) {
    auto it = std::find_if(types_.begin(), types_.end(), [&](const rcss::PlayerType& t) { return t.id == pt->type.id; });
    if (it != types_.end()) *it = pt->type;
    else types_.push_back(pt->type);
    return {};
  }
  if (const auto* w = std::get_if<rcss::WarningMsg>(&msg)) {
    if (w->text.find("sub") != std::string::npos || w->text.find("type") != std::string::npos ||
        w->text.find("player") != std::string::npos) {
      ++changes_refused_;
      events_.push_back("refused time " + std::to_string(time_) + " (warning " + w->text + ")");
    }
    return {};
  }
  if (const auto* e = std::get_if<rcss::ErrorMsg>(&msg)) {
    ++changes_refused_;
    events_.push_back("refused time " + std::to_string(time_) + " (error " + e->text + ")");
    return {};
  }
  if (const auto* ch = std::get_if<rcss::ChangePlayerTypeMsg>(&msg)) {
    // One of ours changed (the coach is told the type): count the use after the kick-off. At
    // the first kick-off the server's own assignment is counted when play starts (below).
    if (ch->type && !ch->goalie && kicked_off_ && time_ > 0) {
      if (static_cast<int>(used_.size()) <= *ch->type) used_.resize(static_cast<std::size_t>(*ch->type) + 1, 0);
      ++used_[static_cast<std::size_t>(*ch->type)];
      stamina_.recover_all(game.server(), game.player_type(*ch->type), ch->unum);
    }
    return {};
  }
  const auto* see = std::get_if<rcss::SeeGlobalMsg>(&msg);
  if (!see) return {};

  const auto& mode = game.play_mode();
  time_ = see->time;
  for (const auto& p : see->players) {
    if (p.team != game.team_name() || p.unum < 1 || p.unum > 11) continue;
    seen_[static_cast<std::size_t>(p.unum)] = true;
    const auto& type = game.player_type(game.our_type_id(p.unum));
    stamina_.observe(game.server(), see->time, SeenMate{p.unum, geom::Vec2(p.vx, p.vy), p.body}, type);
  }
  // A half's kick-off (not the kick-off after a goal) restores everyone
  // while in normal time (rcssserver stadium.cpp kickOff).
  if (mode.kind == PlayModeKind::kKickOff && last_mode_ != PlayModeKind::kKickOff &&
      half_kick_off(see->time, game.server().half_time_cycles()))
    for (int u = 1; u <= 11; ++u) stamina_.recover_all(game.server(), game.player_type(game.our_type_id(u)), u);
  last_mode_ = mode.kind;
  if (!kicked_off_ && see->time > 0) {
    kicked_off_ = true;
    used_.assign(static_cast<std::size_t>(std::max<int>(game.player_params().player_types, 1)), 0);
    for (int u = 1; u <= 11; ++u) {
      const int t = game.our_type_id(u);
      if (t >= 0 && t < static_cast<int>(used_.size())) ++used_[static_cast<std::size_t>(t)];
    }
  }

  const int n_types = game.player_params().player_types;
  const bool all_types = n_types > 0 && static_cast<int>(types_.size()) >= n_types;
  if (!initial_done_ && !kicked_off_ && mode.kind == PlayModeKind::kBeforeKickOff && all_types &&
      std::all_of(seen_.begin() + 1, seen_.end(), [](bool s) { return s; })) {
    initial_done_ = true;
    return send(initial_types(game.server(), types_, formations_, formations_.goalie_unum(), limits(game)), game, "types");
  }

  // Substitutions: second half, play stopped, substitutions left.
  const int half = game.server().half_time_cycles();
  const int end = half * 2;
  if (!kicked_off_ || !all_types || see->time < half || see->time >= end - kNoSubsInLastCycles) return {};
  if (mode.kind == PlayModeKind::kPlayOn || mode.kind == PlayModeKind::kBeforeKickOff ||
      mode.kind == PlayModeKind::kTimeOver || mode.kind == PlayModeKind::kPenaltySetup ||
      mode.kind == PlayModeKind::kPenaltyReady || mode.kind == PlayModeKind::kPenaltyTaken)
    return {};
  if (subs_made_ >= game.player_params().subs_max) return {};
  const int left = end - see->time;
  int tired = 0;
  double worst = 1e18;
  for (int u = 1; u <= 11; ++u) {
    if (u == formations_.goalie_unum() || substituted_[static_cast<std::size_t>(u)]) continue;
    const auto& s = stamina_.estimate(u);
    if (s.capacity >= kCapacityPerCycleLeft * left) continue;
    const double how = s.capacity / std::max(1, left);
    if (how < worst) worst = how, tired = u;
  }
  if (tired == 0) return {};
  const auto change = substitute(game.server(), types_, formations_, tired, limits(game));
  if (!change || game.player_type(change->type).real_speed_max(game.server()) < kMinSubstituteSpeed) return {};
  ++subs_made_;
  substituted_[static_cast<std::size_t>(tired)] = true;  // once each: a fresh player lasts the match
  return send({*change}, game, "substitute");
}

}  // namespace parallax::coach
