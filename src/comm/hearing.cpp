#include "comm/hearing.h"

#include <cmath>

#include "comm/say_codec.h"

namespace parallax::comm {

namespace {
void hear_one(world::WorldModel& wm, const HeardPlayer& p, double step) {
  if (p.teammate && p.unum == wm.game().unum()) return;  // ourselves: we know better
  const double q = step / std::sqrt(12.0);
  wm.hear_player(p.teammate, p.unum, p.pos, std::sqrt(kHeardPlayerSigma * kHeardPlayerSigma + q * q));
}
}  // namespace

bool apply_heard(const rcss::HearMsg& h, world::WorldModel& wm) {
  if (h.sender != rcss::HearSender::kOurPlayer || h.partial || !h.unum || *h.unum == wm.game().unum()) return false;
  const auto kind = wm.game().play_mode().kind;
  if (kind == rcss::PlayModeKind::kBeforeKickOff || kind == rcss::PlayModeKind::kTimeOver) return false;
  const auto m = decode(h.text);
  if (!m) return false;
  if (m->ball) {
    const BallReport& b = *m->ball;
    wm.hear_ball(b.pos, heard_ball_sigma(b.sigma_class), b.vel);
    if (b.pass_receiver > 0) wm.hear_pass(b.pass_receiver);
    if (b.player) hear_one(wm, *b.player, kPlayerStep);
  }
  if (m->players)
    for (const auto& p : m->players->players) hear_one(wm, p, kPlayersStep);
  return true;
}

}  // namespace parallax::comm
