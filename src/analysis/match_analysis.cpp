// The match analysis; see match_analysis.h for the definitions.
#include "analysis/match_analysis.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>

namespace parallax::analysis {

using replay::RcgLog;
using replay::RcgPlayer;
using replay::RcgShow;
using rcss::PlayModeKind;
namespace sb = replay::state_bit;

const char* to_string(TouchKind k) {
  switch (k) {
    case TouchKind::kKick: return "kick";
    case TouchKind::kTackle: return "tackle";
    case TouchKind::kCatch: return "catch";
  }
  return "?";
}
const char* to_string(PassResult r) {
  switch (r) {
    case PassResult::kCompleted: return "completed";
    case PassResult::kIntercepted: return "intercepted";
    case PassResult::kOut: return "out";
    case PassResult::kOffside: return "offside";
  }
  return "?";
}
const char* to_string(ShotResult r) {
  switch (r) {
    case ShotResult::kGoal: return "goal";
    case ShotResult::kSaved: return "saved";
    case ShotResult::kBlocked: return "blocked";
    case ShotResult::kMissed: return "missed";
    case ShotResult::kOther: return "other";
  }
  return "?";
}
const char* to_string(DribbleEnd e) {
  switch (e) {
    case DribbleEnd::kPass: return "pass";
    case DribbleEnd::kShot: return "shot";
    case DribbleEnd::kLost: return "lost";
    case DribbleEnd::kStopped: return "stopped";
  }
  return "?";
}

std::optional<double> free_path_crossing_y(Vec2 pos, Vec2 vel, double decay, double line_x) {
  const double dir = line_x > pos.x() ? 1.0 : -1.0;
  for (int i = 0; i < 300; ++i) {
    if (vel.x() * dir <= 1e-3 || vel.norm() < 0.05) return std::nullopt;
    const Vec2 next = pos + vel;
    if ((next.x() - line_x) * dir >= 0.0) {
      const double f = (line_x - pos.x()) / vel.x();
      return pos.y() + f * vel.y();
    }
    pos = next;
    vel *= decay;
  }
  return std::nullopt;
}

namespace {

constexpr double kPitchHalfLength = 52.5, kPitchHalfWidth = 34.0;
constexpr double kPenaltyX = 36.0, kPenaltyHalfWidth = 20.16;
constexpr double kThird = 105.0 / 6.0;  // 17.5: the thirds' borders at x = +-17.5
constexpr std::size_t kChainLength = 5;

double attack_sign(char side) { return side == 'l' ? 1.0 : -1.0; }
char other(char side) { return side == 'l' ? 'r' : 'l'; }

int heat_cell(const Vec2& p) {
  const int ix = std::clamp(static_cast<int>((p.x() + kPitchHalfLength) / 105.0 * kHeatBinsX), 0, kHeatBinsX - 1);
  const int iy = std::clamp(static_cast<int>((p.y() + kPitchHalfWidth) / 68.0 * kHeatBinsY), 0, kHeatBinsY - 1);
  return iy * kHeatBinsX + ix;
}

bool in_penalty_area_attacked_by(char side, const Vec2& p) {
  return p.x() * attack_sign(side) > kPenaltyX && std::fabs(p.y()) < kPenaltyHalfWidth;
}

// Why play stopped, seen from the analysis.
enum class StopKind { kOut, kGoal, kOffside, kOther };

struct Stop {
  StopKind kind = StopKind::kOther;
  char side = 'l';  // goal: the scoring side; offside: the offending side
};

std::optional<Stop> stop_of(const rcss::PlayMode& m) {
  const char s = m.side && *m.side == rcss::Side::kRight ? 'r' : 'l';
  switch (m.kind) {
    case PlayModeKind::kKickIn:
    case PlayModeKind::kCornerKick:
    case PlayModeKind::kGoalKick: return Stop{StopKind::kOut, s};
    case PlayModeKind::kGoal: return Stop{StopKind::kGoal, s};
    case PlayModeKind::kOffside: return Stop{StopKind::kOffside, s};
    case PlayModeKind::kPlayOn:
    case PlayModeKind::kGoalieCatchBall: return std::nullopt;
    // A goalie's catch is followed by his free kick; the catch already ended the action.
    case PlayModeKind::kFreeKick: return std::nullopt;
    default: return Stop{StopKind::kOther, s};
  }
}

// The second-last opponent of `side` along its attack (the offside line's defender).
double second_last_defender(const RcgShow& s, char side) {
  const double sign = attack_sign(side);
  std::vector<double> xs;
  for (const auto& p : s.players)
    if (p.enabled() && p.side == other(side)) xs.push_back(p.pos.x() * sign);
  std::sort(xs.rbegin(), xs.rend());
  return xs.size() >= 2 ? xs[1] : 0.0;
}

class Analyser {
 public:
  Analyser(const RcgLog& log, const std::string& file) : log_(log) {
    out_.file = file;
    out_.left.name = log.team_left;
    out_.right.name = log.team_right;
    for (int k = 0; k < 11; ++k) {
      out_.left.players[k].unum = k + 1;
      out_.right.players[k].unum = k + 1;
    }
    const std::size_t cells = static_cast<std::size_t>(kHeatBinsX * kHeatBinsY);
    out_.heat_all.assign(cells, 0);
    out_.heat_left.assign(cells, 0);
    out_.heat_right.assign(cells, 0);
    if (!log.scores.empty()) {
      out_.score_left = log.scores.back().left;
      out_.score_right = log.scores.back().right;
    }
  }

  MatchAnalysis run() {
    const auto& shows = log_.shows;
    for (std::size_t i = 0; i < shows.size(); ++i) step(i);
    if (run_) close_run(std::nullopt, std::nullopt);
    finish();
    return std::move(out_);
  }

 private:
  struct Run {
    char side = 'l';
    int unum = 0;
    std::vector<Touch> touches;
    std::size_t show = 0;  // the show of the last touch
  };

  PlayerStats& player(char side, int unum) { return out_.team(side).players[unum - 1]; }

  void step(std::size_t i) {
    const RcgShow& cur = log_.shows[i];
    out_.last_time = cur.time;
    const rcss::PlayMode prev_mode = i > 0 ? log_.shows[i - 1].playmode : rcss::PlayMode{};
    const bool mode_changed = i > 0 && cur.playmode != prev_mode;
    if (mode_changed || i == 0) count_mode(cur.playmode);
    if (mode_changed && cur.playmode.kind == PlayModeKind::kDropBall && prev_mode.side) {
      switch (prev_mode.kind) {  // a restart nobody took within drop_ball_time
        case PlayModeKind::kKickOff:
        case PlayModeKind::kKickIn:
        case PlayModeKind::kCornerKick:
        case PlayModeKind::kGoalKick:
        case PlayModeKind::kFreeKick:
        case PlayModeKind::kIndirectFreeKick:
          ++out_.team(*prev_mode.side == rcss::Side::kRight ? 'r' : 'l').set_play_timeouts;
          break;
        default: break;
      }
    }
    std::vector<Touch> touches = i > 0 ? touches_at(i) : std::vector<Touch>{};
    std::optional<Stop> stop;
    if (mode_changed) stop = stop_of(cur.playmode);
    // An offside is called on the offside player's touch: that touch does not count, and the
    // pass that found him ends offside.
    if (stop && stop->kind == StopKind::kOffside)
      touches.erase(std::remove_if(touches.begin(), touches.end(),
                                   [&](const Touch& t) { return t.side == stop->side; }),
                    touches.end());
    for (const Touch& t : touches) on_touch(t, i);
    if (stop) on_stop(*stop, cur);
    if (cur.playmode.kind == PlayModeKind::kPlayOn && cur.stoppage_index == 0) count_play_on(cur);
    if (i > 0) count_players(log_.shows[i - 1], cur);
  }

  std::vector<Touch> touches_at(std::size_t i) {
    const RcgShow& prev = log_.shows[i - 1];
    const RcgShow& cur = log_.shows[i];
    std::vector<Touch> out;
    for (std::size_t k = 0; k < cur.players.size(); ++k) {
      const RcgPlayer& a = prev.players[k];
      const RcgPlayer& b = cur.players[k];
      if (!a.enabled() || !b.enabled()) continue;
      if (b.has(sb::kYellow) && !a.has(sb::kYellow)) ++out_.team(b.side).yellow_cards;
      if (b.has(sb::kRed) && !a.has(sb::kRed)) ++out_.team(b.side).red_cards;
      auto rose = [&](int c) { return b.counters[c] > a.counters[c]; };
      Touch t;
      t.time = cur.time;
      t.side = b.side;
      t.unum = b.unum;
      t.pos = prev.ball.pos;
      t.pos_after = cur.ball.pos;
      t.vel_after = cur.ball.vel;
      t.player_pos = prev.players[k].pos;
      t.goalie = b.has(sb::kGoalie);
      if (rose(replay::kCountTackle)) {
        TeamStats& team = out_.team(b.side);
        ++team.tackles;
        ++player(b.side, b.unum).tackles;
        if (b.has(sb::kTackle) && !b.has(sb::kTackleFault)) {
          ++team.tackles_won;
          ++player(b.side, b.unum).tackles_won;
          t.kind = TouchKind::kTackle;
          out.push_back(t);
        } else {
          ++team.tackles_lost;
        }
        continue;
      }
      if (rose(replay::kCountCatch) && b.has(sb::kCatch) && !b.has(sb::kCatchFault)) {
        ++out_.team(b.side).catches;
        t.kind = TouchKind::kCatch;
        out.push_back(t);
        continue;
      }
      if (rose(replay::kCountKick)) {
        t.kind = TouchKind::kKick;
        out.push_back(t);
      }
    }
    return out;
  }

  void on_touch(const Touch& t, std::size_t show) {
    out_.touches.push_back(t);
    ++player(t.side, t.unum).touches;
    recent_.push_back(t);
    if (recent_.size() > kChainLength) recent_.pop_front();
    last_touch_side_ = t.side;
    if (run_ && (run_->side != t.side || run_->unum != t.unum)) close_run(t, std::nullopt);
    if (!run_) run_ = Run{t.side, t.unum, {}, show};
    run_->touches.push_back(t);
    run_->show = show;
  }

  void on_stop(const Stop& stop, const RcgShow& cur) {
    if (run_) close_run(std::nullopt, stop, &cur);
    if (stop.kind == StopKind::kGoal) record_goal(stop.side, cur);
    last_touch_side_ = 0;
    in_area_ = 0;
  }

  void record_goal(char scoring, const RcgShow& cur) {
    GoalDetail g;
    g.time = cur.time;
    g.side = scoring;
    g.chain.assign(recent_.begin(), recent_.end());
    if (!recent_.empty()) {
      const Touch& last = recent_.back();
      g.own_goal = last.side != scoring;
      g.scorer = last.unum;
      g.shot_pos = last.pos;
      if (g.own_goal) {  // the scoring side's last kick, if any, is where the attack ended
        for (auto it = recent_.rbegin(); it != recent_.rend(); ++it)
          if (it->side == scoring) {
            g.shot_pos = it->pos;
            break;
          }
      }
    }
    out_.team(scoring).goals_detail.push_back(g);
    ++out_.team(scoring).goals;
    recent_.clear();
  }

  // Ends the current run: `next` is the touch by another player, or `stop` why play stopped.
  void close_run(const std::optional<Touch>& next, const std::optional<Stop>& stop,
                 const RcgShow* stop_show = nullptr) {
    const Run run = *run_;
    run_.reset();
    const Touch& last = run.touches.back();
    TeamStats& team = out_.team(run.side);
    const double sign = attack_sign(run.side);
    std::optional<DribbleEnd> dribble_end;
    int kicks = 0;
    for (const auto& t : run.touches) kicks += t.kind == TouchKind::kKick;
    const bool dribble = kicks >= 2 && geom::dist(run.touches.front().pos, last.pos) >= kDribbleLength;

    const double decay = log_.server.ball_decay;
    const auto cross = last.kind == TouchKind::kCatch
                           ? std::nullopt
                           : free_path_crossing_y(last.pos_after, last.vel_after, decay, sign * kPitchHalfLength);
    const bool shot = cross && std::fabs(*cross) <= kGoalHalfWidth + kShotWideMargin;
    if (shot || last.kind == TouchKind::kKick) {
      if (shot) {
        Shot s;
        s.time = last.time;
        s.side = run.side;
        s.unum = run.unum;
        s.pos = last.pos;
        s.speed = last.vel_after.norm() / decay;
        s.cross_y = *cross;
        s.on_target = std::fabs(*cross) <= kGoalHalfWidth + log_.server.ball_size;
        if (next) {
          s.result = next->side == run.side ? ShotResult::kOther
                     : next->goalie         ? ShotResult::kSaved
                                            : ShotResult::kBlocked;
        } else if (stop) {
          s.result = stop->kind == StopKind::kGoal && stop->side == run.side ? ShotResult::kGoal
                     : stop->kind == StopKind::kOut                          ? ShotResult::kMissed
                                                                             : ShotResult::kOther;
        }
        ++team.shots;
        ++player(run.side, run.unum).shots;
        team.shots_on_target += s.on_target;
        team.shots_saved += s.result == ShotResult::kSaved;
        team.shots_blocked += s.result == ShotResult::kBlocked;
        team.shots_missed += s.result == ShotResult::kMissed;
        team.shots_scored += s.result == ShotResult::kGoal;
        out_.shots.push_back(s);
        dribble_end = DribbleEnd::kShot;
      } else {
        const double speed = last.vel_after.norm() / decay;
        const bool to_teammate = next && next->side == run.side;
        const bool fast = speed >= kPassSpeed;
        std::optional<PassResult> result;
        if (to_teammate) {
          result = PassResult::kCompleted;
        } else if (next && fast) {
          result = PassResult::kIntercepted;
        } else if (!next && stop && fast && stop->kind == StopKind::kOut) {
          result = PassResult::kOut;
        } else if (!next && stop && stop->kind == StopKind::kOffside && stop->side == run.side) {
          result = PassResult::kOffside;
        } else if (next) {
          ++team.possession_lost;
          dribble_end = DribbleEnd::kLost;
        }
        if (result) {
          Pass p;
          p.time = last.time;
          p.side = run.side;
          p.from = run.unum;
          p.from_pos = last.pos;
          p.speed = speed;
          p.result = *result;
          if (next) {
            p.to_pos = next->pos;
            p.end_time = next->time;
          } else if (stop_show) {
            p.to_pos = stop_show->ball.pos;
            p.end_time = stop_show->time;
          }
          p.length = geom::dist(p.from_pos, p.to_pos);
          p.forward = (p.to_pos.x() - p.from_pos.x()) * sign > 0.0;
          if (*result == PassResult::kCompleted) {
            p.to = next->unum;
            const RcgShow& at = log_.shows[receive_show_index(next->time)];
            p.through = next->pos.x() * sign > second_last_defender(at, run.side) &&
                        next->pos.x() * sign > p.from_pos.x() * sign;
          }
          record_pass(p);
          dribble_end = DribbleEnd::kPass;
        }
      }
    } else if (next && next->side != run.side) {
      ++team.possession_lost;
      dribble_end = DribbleEnd::kLost;
    }
    if (dribble) {
      Dribble d;
      d.start_time = run.touches.front().time;
      d.end_time = last.time;
      d.side = run.side;
      d.unum = run.unum;
      d.start = run.touches.front().pos;
      d.end = last.pos;
      d.kicks = kicks;
      d.end_kind = dribble_end.value_or(next ? DribbleEnd::kLost : DribbleEnd::kStopped);
      ++team.dribbles;
      team.dribbles_to_pass += d.end_kind == DribbleEnd::kPass;
      team.dribbles_to_shot += d.end_kind == DribbleEnd::kShot;
      team.dribbles_lost += d.end_kind == DribbleEnd::kLost;
      team.dribbles_stopped += d.end_kind == DribbleEnd::kStopped;
      out_.dribbles.push_back(d);
    }
  }

  std::size_t receive_show_index(int time) const {
    // The first show at `time` (shows are in time order).
    const auto& shows = log_.shows;
    auto it = std::lower_bound(shows.begin(), shows.end(), time,
                               [](const RcgShow& s, int t) { return s.time < t; });
    return it == shows.end() ? shows.size() - 1 : static_cast<std::size_t>(it - shows.begin());
  }

  void record_pass(const Pass& p) {
    TeamStats& team = out_.team(p.side);
    ++team.passes_attempted;
    ++player(p.side, p.from).passes;
    switch (p.result) {
      case PassResult::kCompleted:
        ++team.passes_completed;
        ++player(p.side, p.from).passes_completed;
        completed_length_[p.side == 'l' ? 0 : 1] += p.length;
        break;
      case PassResult::kIntercepted: ++team.passes_intercepted; break;
      case PassResult::kOut: ++team.passes_out; break;
      case PassResult::kOffside: ++team.passes_offside; break;
    }
    if (p.forward) ++team.passes_forward; else ++team.passes_backward;
    team.through_passes += p.through;
    out_.passes.push_back(p);
  }

  void count_mode(const rcss::PlayMode& m) {
    if (!m.side) return;
    const char s = *m.side == rcss::Side::kRight ? 'r' : 'l';
    TeamStats& team = out_.team(s);
    switch (m.kind) {
      case PlayModeKind::kOffside: ++team.offsides; break;
      case PlayModeKind::kFreeKickFault: ++team.free_kick_faults; break;
      case PlayModeKind::kBackPass: ++team.back_passes; break;
      case PlayModeKind::kCatchFault: ++team.catch_faults; break;
      case PlayModeKind::kFoulCharge:
      case PlayModeKind::kFoulPush: ++team.fouls; break;
      case PlayModeKind::kKickOff: ++team.set_plays["kick_off"]; break;
      case PlayModeKind::kKickIn: ++team.set_plays["kick_in"]; break;
      case PlayModeKind::kCornerKick: ++team.set_plays["corner_kick"]; break;
      case PlayModeKind::kGoalKick: ++team.set_plays["goal_kick"]; break;
      case PlayModeKind::kFreeKick: ++team.set_plays["free_kick"]; break;
      case PlayModeKind::kIndirectFreeKick: ++team.set_plays["indirect_free_kick"]; break;
      default: break;
    }
  }

  // The defending measures (TeamStats::unpressed(), free_attackers()) of one play-on show.
  void count_defending(const RcgShow& s) {
    const Vec2 b = s.ball.pos;
    const RcgPlayer* nearest = nullptr;
    for (const RcgPlayer& p : s.players)
      if (p.enabled() && (!nearest || geom::dist(p.pos, b) < geom::dist(nearest->pos, b))) nearest = &p;
    if (!nearest) return;
    auto field_players_within = [&](char side, const Vec2& at, double r) {
      for (const RcgPlayer& p : s.players)
        if (p.enabled() && p.side == side && !p.has(sb::kGoalie) && geom::dist(p.pos, at) < r) return true;
      return false;
    };
    const char att = nearest->side, def = att == 'l' ? 'r' : 'l';
    TeamStats& d = out_.team(def);
    const Vec2 goal(def == 'l' ? -kPitchHalfLength : kPitchHalfLength, 0.0);
    const bool own_half = def == 'l' ? b.x() < 0.0 : b.x() > 0.0;
    if (own_half && geom::dist(nearest->pos, b) < kHolderRadius) {
      ++d.holder_cycles;
      if (!field_players_within(def, b, kPressRadius)) ++d.unpressed_cycles;
    }
    if (geom::dist(b, goal) >= kDangerBall) return;
    for (const RcgPlayer& p : s.players) {
      if (!p.enabled() || p.side != att || &p == nearest || p.has(sb::kGoalie)) continue;
      if (geom::dist(p.pos, goal) >= kDangerZone) continue;
      ++d.attacker_cycles;
      if (!field_players_within(def, p.pos, kMarkRadius)) ++d.free_attacker_cycles;
    }
  }

  void count_play_on(const RcgShow& s) {
    ++out_.play_on_cycles;
    count_defending(s);
    const Vec2 b = s.ball.pos;
    const int cell = heat_cell(b);
    ++out_.heat_all[static_cast<std::size_t>(cell)];
    const int third = b.x() < -kThird ? 0 : b.x() > kThird ? 2 : 1;
    ++thirds_[third];
    if (last_touch_side_ != 0) {
      ++possession_[last_touch_side_ == 'l' ? 0 : 1];
      ++(last_touch_side_ == 'l' ? out_.heat_left : out_.heat_right)[static_cast<std::size_t>(cell)];
      const bool inside = in_penalty_area_attacked_by(last_touch_side_, b);
      if (inside && in_area_ != last_touch_side_) ++out_.team(last_touch_side_).penalty_area_entries;
      in_area_ = inside ? last_touch_side_ : 0;
    } else {
      in_area_ = 0;
    }
  }

  void count_players(const RcgShow& prev, const RcgShow& cur) {
    if (cur.time != prev.time + 1) return;
    if (cur.playmode.allows_move()) return;
    for (std::size_t k = 0; k < cur.players.size(); ++k) {
      const RcgPlayer& a = prev.players[k];
      const RcgPlayer& b = cur.players[k];
      if (!a.enabled() || !b.enabled()) continue;
      const double d = geom::dist(a.pos, b.pos);
      if (d < 3.0) player(b.side, b.unum).distance += d;  // longer: moved by the referee
    }
  }

  void finish() {
    // A won tackle is kept when the next touch by anyone else is his side's.
    const auto& ts = out_.touches;
    for (std::size_t i = 0; i < ts.size(); ++i) {
      if (ts[i].kind != TouchKind::kTackle) continue;
      for (std::size_t j = i + 1; j < ts.size(); ++j) {
        if (ts[j].side == ts[i].side && ts[j].unum == ts[i].unum) continue;
        if (ts[j].side == ts[i].side) ++out_.team(ts[i].side).tackles_kept;
        break;
      }
    }
    const double po = std::max(1, out_.play_on_cycles);
    for (char side : {'l', 'r'}) {
      TeamStats& team = out_.team(side);
      const int k = side == 'l' ? 0 : 1;
      team.possession = possession_[k] / po;
      // Own, middle, attacking third from the side's point of view.
      team.territory = side == 'l' ? std::array<double, 3>{thirds_[0] / po, thirds_[1] / po, thirds_[2] / po}
                                   : std::array<double, 3>{thirds_[2] / po, thirds_[1] / po, thirds_[0] / po};
      team.pass_length_mean = team.passes_completed > 0 ? completed_length_[k] / team.passes_completed : 0.0;
    }
    if (!log_.shows.empty()) {
      for (const auto& p : log_.shows.back().players) {
        if (!p.enabled()) continue;
        PlayerStats& ps = player(p.side, p.unum);
        ps.stamina_end = p.stamina;
        ps.type = p.type;
      }
    }
    if (!log_.scores.empty() &&
        (out_.left.goals != out_.score_left || out_.right.goals != out_.score_right)) {
      out_.warnings.push_back("goals counted " + std::to_string(out_.left.goals) + ":" +
                              std::to_string(out_.right.goals) + " but the log's score is " +
                              std::to_string(out_.score_left) + ":" + std::to_string(out_.score_right));
    }
  }

  const RcgLog& log_;
  MatchAnalysis out_;
  std::optional<Run> run_;
  std::deque<Touch> recent_;
  char last_touch_side_ = 0;
  char in_area_ = 0;
  std::array<int, 2> possession_{};
  std::array<int, 3> thirds_{};
  std::array<double, 2> completed_length_{};
};

}  // namespace

MatchAnalysis analyse(const RcgLog& log, const std::string& file) { return Analyser(log, file).run(); }

}  // namespace parallax::analysis
