// Constructed scenes for the ball race and the on-ball actions: the default player type's run
// profile, players placed by hand, self at index 0 with the ball in front of him.
#pragma once

#include <optional>

#include "geom/angle.h"
#include "rcss/params.h"
#include "tactics/ball_race.h"
#include "tactics/on_ball_actions.h"

namespace parallax::tactics {
namespace {

const rcss::ServerParams kSp;
const rcss::PlayerType kType = rcss::default_player_type(kSp);
const RunProfile kRun(kSp, kType);

RacePlayer player(bool mate, const Vec2& pos, int unum, std::optional<double> body = std::nullopt) {
  RacePlayer p;
  p.pos = pos;
  p.body = body;
  p.run = &kRun;
  p.decay = kType.player_decay;
  p.inertia = kType.inertia_moment;
  p.control = kType.kickable_area(kSp);
  p.teammate = mate;
  p.unum = unum;
  return p;
}

// Self (index 0) at `me` with the ball 0.5 m in front, facing `body`.
struct Scene {
  RaceField field;
  HolderState root;
  Scene(const Vec2& me, double body = 0.0) {
    field.sp = &kSp;
    RacePlayer s = player(true, me, 10, body);
    s.self = true;
    field.players.push_back(s);
    root.holder = 0;
    root.ball = me + geom::polar(0.5, body);
    root.body = body;
    root.kick_accel = 2.2;
  }
  int mate(const Vec2& pos, int unum) {
    field.players.push_back(player(true, pos, unum));
    return static_cast<int>(field.players.size()) - 1;
  }
  int opp(const Vec2& pos, int unum, double uncertainty = 0.0, bool goalie = false) {
    RacePlayer p = player(false, pos, unum);
    p.uncertainty = uncertainty;
    p.goalie = goalie;
    if (goalie) p.control = 1.3;
    field.players.push_back(p);
    return static_cast<int>(field.players.size()) - 1;
  }
};

}  // namespace
}  // namespace parallax::tactics
