// The recorded-match check; see log_check.h. The bounds are the server's noise radii (player_rand,
// ball_rand, kick_rand, turn noise) plus the rcg's quantisation (1e-4 lengths, 1e-3 angles).
#include "physics/log_check.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include "physics/ball_model.h"
#include "physics/collision.h"
#include "physics/player_model.h"

namespace parallax::physics {

namespace {

using replay::RcgPlayer;
using replay::RcgShow;
using replay::RclEntry;
namespace bit = replay::state_bit;

// Slack for quantised inputs and outputs: three vectors read at 1e-4 resolution.
constexpr double kLenSlack = 3.0 * 0.5e-4 * 1.4143 + 1e-6;
constexpr double kAngSlack = 2.0 * 0.5e-3 + 1e-6;

// The state a game-log player carries, as the physics model's player state.
PlayerState state_of(const RcgPlayer& p) {
  PlayerState s;
  s.pos = p.pos;
  s.vel = p.vel;
  s.body = p.body;
  s.neck = p.neck;
  s.stamina = p.stamina;
  s.effort = p.effort;
  s.recovery = p.recovery;
  s.capacity = p.capacity;
  return s;
}

// One player's body command and neck command for one cycle, as the server would apply them.
struct CycleCommands {
  const rcss::SExp* main = nullptr;  // first dash/turn/kick/tackle/catch (move only if legal)
  std::optional<double> neck;
  int mains = 0;
};

bool is_main(std::string_view n) {
  return n == "dash" || n == "turn" || n == "kick" || n == "tackle" || n == "catch" || n == "move";
}

bool kick_illegal(const rcss::PlayMode& m) {
  using K = rcss::PlayModeKind;
  switch (m.kind) {
    case K::kBeforeKickOff: case K::kGoal: case K::kOffside: case K::kIllegalDefense:
    case K::kFoulCharge: case K::kFoulPush: case K::kBackPass: case K::kFreeKickFault:
    case K::kCatchFault: case K::kTimeOver:
      return true;
    default:
      return false;
  }
}

struct Checker {
  const replay::RcgLog& rcg;
  const rcss::ServerParams& sp;
  CheckReport rep;
  bool ball_held = false;  // a goalie holds the ball: it follows him until he kicks

  void exclude(const std::string& why) { ++rep.excluded[why]; }

  void record(StepKind k, double pos_err, double pos_bound, double vel_err, double vel_bound,
              double ang_err, double ang_bound, const std::string& where) {
    KindStats& s = rep.kinds[static_cast<int>(k)];
    ++s.checked;
    s.max_pos_err = std::max(s.max_pos_err, pos_err);
    s.max_vel_err = std::max(s.max_vel_err, vel_err);
    s.max_angle_err = std::max(s.max_angle_err, ang_err);
    double ratio = 0.0;
    if (pos_bound > 0) ratio = std::max(ratio, pos_err / pos_bound);
    if (vel_bound > 0) ratio = std::max(ratio, vel_err / vel_bound);
    if (ang_bound > 0) ratio = std::max(ratio, ang_err / ang_bound);
    if (ratio > s.max_ratio) {
      s.max_ratio = ratio;
      s.worst = where;
    }
    if (ratio > 1.0) {
      ++s.out_of_bounds;
      if (rep.violations.size() < 40) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s %s: pos %.5f/%.5f vel %.5f/%.5f ang %.4f/%.4f",
                      kind_name(k), where.c_str(), pos_err, pos_bound, vel_err, vel_bound, ang_err,
                      ang_bound);
        rep.violations.push_back(buf);
      }
    }
  }

  static std::string where(const RcgShow& a, const char* who) {
    return std::to_string(a.time) + "," + std::to_string(a.stoppage_index) + " " + who;
  }

  // Checks a moving object: observed end state against pos + v1 with noise radius rand*|v1|.
  void check_motion(StepKind k, const Vec2& pos_a, const Vec2& v1, double rand, double extra_vel_noise,
                    double decay, const Vec2& pos_b, const Vec2& vel_b, double ang_err, double ang_bound,
                    const std::string& w) {
    const double noise = rand * (v1.norm() + extra_vel_noise) + extra_vel_noise;
    const double pos_err = (pos_b - (pos_a + v1)).norm();
    const double vel_err = (vel_b - v1 * decay).norm();
    record(k, pos_err, noise + kLenSlack, vel_err, decay * noise + kLenSlack, ang_err, ang_bound, w);
  }

  void check_player(const RcgShow& a, const RcgShow& b, int i, const CycleCommands& cc,
                    bool collided);
  void check_ball(const RcgShow& a, const RcgShow& b, const std::array<CycleCommands, 22>& cmds);
  void check_stamina(const RcgShow& a, const RcgShow& b, int i, const CycleCommands& cc);
};

const char* player_name(int i) {
  static char names[22][8];
  std::snprintf(names[i], sizeof names[i], "%c%d", i < 11 ? 'l' : 'r', i % 11 + 1);
  return names[i];
}

// The dash a command asks for, as two legs; nullopt legs when absent.
struct Legs {
  std::optional<LegDash> left, right;
};
std::optional<Legs> parse_dash(const rcss::SExp& c) {
  Legs legs;
  if (c.items.size() >= 2 && c.items[1].is_list()) {
    for (std::size_t k = 1; k < c.items.size(); ++k) {
      const rcss::SExp& leg = c.items[k];
      if (!leg.is_list() || leg.items.size() < 2) return std::nullopt;
      const auto p = leg.items[1].number();
      const auto d = leg.items.size() > 2 ? leg.items[2].number() : std::optional<double>(0.0);
      if (!p || !d) return std::nullopt;
      (leg.head() == "l" ? legs.left : legs.right) = LegDash{*p, *d};
    }
    return legs;
  }
  const auto p = replay::command_number(c, 0);
  if (!p) return std::nullopt;
  const double d = replay::command_number(c, 1).value_or(0.0);
  legs.left = legs.right = LegDash{*p, d};
  return legs;
}

void Checker::check_player(const RcgShow& a, const RcgShow& b, int i, const CycleCommands& cc,
                           bool collided) {
  const RcgPlayer& pa = a.players[i];
  const RcgPlayer& pb = b.players[i];
  const rcss::PlayerType& type = rcg.type_of(pa);
  const std::string w = where(a, player_name(i));
  auto delta = [&](int c) { return pb.counters[c] - pa.counters[c]; };
  if (delta(replay::kCountMove) > 0) return exclude("player moved by (move)");
  if (delta(replay::kCountCatch) > 0) return exclude("goalie caught (teleported)");
  if (pb.has(bit::kPostCollide)) return exclude("player hit a post");
  if (pa.type != pb.type) return exclude("player type changed");

  const std::string name = cc.main ? std::string(cc.main->head()) : std::string();
  const bool dashed = delta(replay::kCountDash) > 0, turned = delta(replay::kCountTurn) > 0;
  if (dashed != (name == "dash") || turned != (name == "turn"))
    return exclude("player counters disagree with rcl (late or blocked command)");

  PlayerState s = state_of(pa);

  Vec2 accel = Vec2::Zero();
  double body_pred = pa.body, body_noise = 0.0;
  StepKind kind = StepKind::kPlayerFree;
  if (name == "dash") {
    const auto legs = parse_dash(*cc.main);
    if (!legs) return exclude("unparsable dash");
    const DashEffect e = dash_effect(sp, type, s, legs->left, legs->right);
    accel = e.accel;
    if (e.rotates) {
      body_pred = pa.body + e.omega_deg;
      body_noise = std::fabs(e.omega_deg) * sp.player_rand;
    }
    kind = StepKind::kDash;
  } else if (name == "turn") {
    const auto m = replay::command_number(*cc.main, 0);
    if (!m) return exclude("unparsable turn");
    const double t = turn_angle(sp, type, s.vel, *m);
    body_pred = pa.body + t;
    // |vel| is read at 1e-4, which moves the inertia divisor a little.
    const double dv = 1.5e-4;
    body_noise = std::fabs(t) * sp.player_rand +
                 std::fabs(std::clamp(*m, sp.minmoment, sp.maxmoment)) * type.inertia_moment * dv;
    kind = StepKind::kTurn;
  }
  // Neck: exact.
  if (cc.neck && delta(replay::kCountTurnNeck) > 0) {
    const double pred = neck_after(sp, pa.neck, *cc.neck);
    const double err = std::fabs(pred - pb.neck);
    record(StepKind::kTurnNeck, 0, 0, 0, 0, err, kAngSlack, w);
  }
  const double ang_err = std::fabs(geom::angle_diff_deg(pb.body, body_pred));
  const Vec2 v1 = velocity_before_noise(sp, type, s.vel, accel);
  // Outside play_on the referee moves players (clearing the ball, the penalty area, offside
  // lines) and may leave them at rest; such steps are not the model's to predict.
  const bool relocatable = a.playmode.kind != rcss::PlayModeKind::kPlayOn ||
                           b.playmode.kind != rcss::PlayModeKind::kPlayOn;
  if (relocatable) {
    const double noise = sp.player_rand * v1.norm() + kLenSlack;
    const Vec2 vel_pred = collided ? collided_velocity(v1 * type.player_decay) : Vec2(v1 * type.player_decay);
    const bool pos_off = !collided && (pb.pos - (pa.pos + v1)).norm() > noise;
    const double vel_bound = (collided ? 0.1 : 1.0) * type.player_decay * noise + kLenSlack;
    const bool vel_off = (pb.vel - vel_pred).norm() > vel_bound;
    if (pos_off || vel_off) return exclude("player relocated or stopped by the referee (set play)");
  }
  if (collided) {
    // The velocity is reversed and damped; the position is pushed out of the overlap.
    const double noise = sp.player_rand * v1.norm();
    const double vel_err = (pb.vel - collided_velocity(v1 * type.player_decay)).norm();
    record(StepKind::kCollision, 0, 0, vel_err, 0.1 * type.player_decay * noise + kLenSlack, ang_err,
           body_noise + kAngSlack, w);
    return;
  }
  check_motion(kind, pa.pos, v1, sp.player_rand, 0.0, type.player_decay, pb.pos, pb.vel, ang_err,
               body_noise + kAngSlack, w);
}

void Checker::check_stamina(const RcgShow& a, const RcgShow& b, int i, const CycleCommands& cc) {
  const RcgPlayer& pa = a.players[i];
  const RcgPlayer& pb = b.players[i];
  const rcss::PlayerType& type = rcg.type_of(pa);
  if (pa.type != pb.type) return exclude("stamina: player type changed (substitution resets it)");
  PlayerState s = state_of(pa);
  const bool dashed = pb.counters[replay::kCountDash] > pa.counters[replay::kCountDash];
  if (dashed) {
    if (!cc.main || cc.main->head() != "dash") return exclude("stamina: dash not in rcl");
    const auto legs = parse_dash(*cc.main);
    if (!legs) return;
    s.stamina = std::max(0.0, s.stamina - dash_effect(sp, type, s, legs->left, legs->right).consumed);
  }
  update_stamina(sp, type, s);
  // Printed with 6 significant digits: allow that rounding on the inputs and on the output.
  auto err = [](double pred, double obs, double in) {
    return std::fabs(pred - obs) / (6e-6 * (std::fabs(in) + std::fabs(obs)) + 1e-9);
  };
  const double r = std::max({err(s.stamina, pb.stamina, pa.stamina), err(s.effort, pb.effort, pa.effort),
                             err(s.recovery, pb.recovery, pa.recovery),
                             // capacity loses what stamina gained, so stamina's rounding shows in it
                             err(s.capacity, pb.capacity, pa.capacity + pa.stamina)});
  record(StepKind::kStamina, 0, 0, 0, 0, r, 1.0, where(a, player_name(i)));
}

void Checker::check_ball(const RcgShow& a, const RcgShow& b,
                         const std::array<CycleCommands, 22>& cmds) {
  const std::string w = where(a, "ball");
  if (ball_held) {
    bool released = b.playmode.kind == rcss::PlayModeKind::kPlayOn;
    for (int i = 0; i < 22; ++i)
      if (b.players[i].counters[replay::kCountKick] > a.players[i].counters[replay::kCountKick]) released = true;
    ball_held = !released;
    return exclude("ball held by the goalie");
  }
  for (int i = 0; i < 22; ++i) {
    if (b.players[i].counters[replay::kCountCatch] > a.players[i].counters[replay::kCountCatch]) {
      ball_held = b.playmode.kind == rcss::PlayModeKind::kFreeKick;
      return exclude("ball caught by the goalie");
    }
  }
  if (b.playmode != a.playmode && b.playmode.kind != rcss::PlayModeKind::kPlayOn)
    return exclude("ball placed by the referee (mode change)");
  BallState ball{a.ball.pos, a.ball.vel};
  Vec2 accel = Vec2::Zero();
  double kick_noise = 0.0;
  int kicks = 0, tackles = 0;
  bool touched = false;
  for (int i = 0; i < 22; ++i) {
    const RcgPlayer& pa = a.players[i];
    const RcgPlayer& pb = b.players[i];
    if (!pa.enabled()) continue;
    if (pb.has(bit::kBallCollide)) touched = true;
    const rcss::SExp* m = cmds[i].main;
    if (!m) continue;
    const rcss::PlayerType& type = rcg.type_of(pa);
    PlayerState p;
    p.pos = pa.pos;
    p.vel = pa.vel;
    p.body = pa.body;
    if (m->head() == "kick" && pb.counters[replay::kCountKick] > pa.counters[replay::kCountKick]) {
      const auto pw = replay::command_number(*m, 0), dir = replay::command_number(*m, 1);
      if (!pw || !dir) return exclude("unparsable kick");
      if (!ball_kickable(sp, type, p, ball.pos)) return exclude("kick at the kickable edge");
      accel += kick_accel(sp, type, p, ball, *pw, *dir);
      kick_noise += kick_max_rand(sp, type, p, ball, *pw);
      ++kicks;
    } else if (m->head() == "tackle" && pb.has(bit::kTackle) && !pb.has(bit::kTackleFault) &&
               !kick_illegal(a.playmode)) {
      const auto ang = replay::command_number(*m, 0);
      if (!ang) return exclude("unparsable tackle");
      accel += tackle_accel(sp, p, ball, *ang);
      kick_noise += tackle_max_rand(sp, type, p, ball);
      ++tackles;
    }
  }
  const Vec2 v1 = ball_velocity_before_noise(sp, ball.vel, accel);
  // A goal post within reach this step reflects the ball.
  const double reach = v1.norm() + kick_noise + 0.5;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const Vec2 post(sx * (52.5 - 0.06), sy * (7.01 + 0.06));
      if ((ball.pos - post).norm() < reach) return exclude("ball near a goal post");
    }
  if (touched) {
    const double noise = sp.ball_rand * (v1.norm() + kick_noise) + kick_noise;
    const double vel_err = (b.ball.vel - collided_velocity(v1 * sp.ball_decay)).norm();
    record(StepKind::kCollision, 0, 0, vel_err, 0.1 * sp.ball_decay * noise + kLenSlack, 0, 0, w);
    return;
  }
  const StepKind k = tackles > 0 ? StepKind::kTackle : kicks > 0 ? StepKind::kKick : StepKind::kFreeBall;
  check_motion(k, ball.pos, v1, sp.ball_rand, kick_noise, sp.ball_decay, b.ball.pos, b.ball.vel, 0, 0, w);
}

}  // namespace

const char* kind_name(StepKind k) {
  switch (k) {
    case StepKind::kFreeBall: return "free_ball";
    case StepKind::kKick: return "kick";
    case StepKind::kTackle: return "tackle";
    case StepKind::kDash: return "dash";
    case StepKind::kTurn: return "turn";
    case StepKind::kPlayerFree: return "player_free";
    case StepKind::kTurnNeck: return "turn_neck";
    case StepKind::kStamina: return "stamina";
    case StepKind::kCollision: return "collision";
    case StepKind::kCount: break;
  }
  return "?";
}

long CheckReport::total_out_of_bounds() const {
  long n = 0;
  for (const auto& k : kinds) n += k.out_of_bounds;
  return n;
}

CheckReport check_match(const replay::RcgLog& rcg, const std::vector<RclEntry>& rcl) {
  Checker ck{rcg, rcg.server, {}};
  // Commands by the (time, stoppage) at which the server received them.
  std::map<std::pair<int, int>, std::array<CycleCommands, 22>> by_stamp;
  for (const RclEntry& e : rcl) {
    if (e.source != RclEntry::Source::kPlayer) continue;
    const char side = e.team == rcg.team_left ? 'l' : e.team == rcg.team_right ? 'r' : 0;
    if (!side) continue;
    CycleCommands& cc = by_stamp[{e.time, e.stoppage}][RcgShow::index(side, e.unum)];
    for (const rcss::SExp& c : e.commands) {
      const std::string_view n = c.head();
      if (is_main(n)) {
        ++cc.mains;
        if (!cc.main) cc.main = &c;
      } else if (n == "turn_neck" && !cc.neck) {
        cc.neck = replay::command_number(c, 0);
      }
    }
  }
  const std::array<CycleCommands, 22> none{};
  for (std::size_t k = 0; k + 1 < rcg.shows.size(); ++k) {
    const RcgShow& a = rcg.shows[k];
    const RcgShow& b = rcg.shows[k + 1];
    const bool next_cycle = b.time == a.time + 1 && b.stoppage_index == 0;
    const bool next_stoppage = b.time == a.time && b.stoppage_index == a.stoppage_index + 1;
    if (!next_cycle && !next_stoppage) {
      ck.exclude("not consecutive steps (half time / kick-off gap)");
      continue;
    }
    ++ck.rep.step_pairs;
    const auto it = by_stamp.find({a.time, a.stoppage_index});
    const auto& cmds = it == by_stamp.end() ? none : it->second;
    ck.check_ball(a, b, cmds);
    for (int i = 0; i < 22; ++i) {
      if (!a.players[i].enabled() || !b.players[i].enabled()) continue;
      const bool collided = b.players[i].has(replay::state_bit::kBallCollide) ||
                            b.players[i].has(replay::state_bit::kPlayerCollide);
      ck.check_player(a, b, i, cmds[i], collided);
      ck.check_stamina(a, b, i, cmds[i]);
    }
  }
  return ck.rep;
}

std::string format_report(const CheckReport& r) {
  std::ostringstream os;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-12s %9s %6s %11s %11s %10s %9s  %s\n", "kind", "checked", "out",
                "max_pos_m", "max_vel_m", "max_ang", "max/bound", "worst at");
  os << buf;
  for (int k = 0; k < static_cast<int>(StepKind::kCount); ++k) {
    const KindStats& s = r.kinds[k];
    std::snprintf(buf, sizeof buf, "%-12s %9ld %6ld %11.5f %11.5f %10.4f %9.3f  %s\n",
                  kind_name(static_cast<StepKind>(k)), s.checked, s.out_of_bounds, s.max_pos_err,
                  s.max_vel_err, s.max_angle_err, s.max_ratio, s.worst.c_str());
    os << buf;
  }
  os << "step pairs: " << r.step_pairs << "\nexcluded object-steps:\n";
  for (const auto& [why, n] : r.excluded) os << "  " << n << "  " << why << "\n";
  return os.str();
}

}  // namespace parallax::physics
