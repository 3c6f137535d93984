#include "comm/say_policy.h"

#include <algorithm>
#include <vector>

namespace parallax::comm {

namespace {
constexpr double kSelfWeight = 1.2; // our own position is known best, but matters less
// Players seen farther than this are not reported: the sighting's error grows with distance
// (0.13 m within 10 m, 0.44 m at 20-40 m) and a nearer teammate sees them better.
constexpr double kReportRange = 30.0;
// Of a player's last displacement, the share he keeps the next cycle (world/track_filter.cpp).
constexpr double kKeep = 0.94;
// Cycles without a teammate's report of the ball after which whoever sees it says it.
constexpr int kUntoldBall = 2;

// Where a player will be when the say is heard: his last displacement (the printed velocity is
// after the decay) mostly kept.
geom::Vec2 next_pos(const geom::Vec2& pos, const geom::Vec2& vel, double decay) {
  return pos + vel * (kKeep / std::max(0.1, decay));
}

// A player's type decay (the default type's while his type is unknown).
double decay_of(const world::GameState& g, bool mate, int unum) {
  return g.player_type(mate ? g.our_type_id(unum) : g.their_type_id(unum)).player_decay;
}

bool speaking_mode(const world::WorldModel& wm) {
  const auto k = wm.game().play_mode().kind;
  return k != rcss::PlayModeKind::kBeforeKickOff && k != rcss::PlayModeKind::kTimeOver &&
         k != rcss::PlayModeKind::kGoal;
}
}  // namespace

std::optional<std::string> choose_say(const world::WorldModel& wm, int pass_receiver) {
  if (!speaking_mode(wm) || !wm.self().localized) return std::nullopt;
  const int max_len = wm.game().server().say_msg_size;
  const int me = wm.game().unum();
  const auto& g = wm.game();
  const auto& ball = wm.ball();
  // Our tackle is a kick for the back-pass rule (rcssserver CatchRef::tackleTaken): said with the
  // receiver, so that our goalie does not catch the ball it sends him. 7 of the 8 back passes
  // called on us in 10 matches (s17a) were his catch after our tackle off an attacker, the tackler
  // 1-2 m from the ball (beyond the reach he judges touches by) and his tackle unseen. Said at
  // once: 0 back passes in 20 matches (s17c, s17d). Said only the cycle after, once seen to have
  // moved the ball: 9 in 20 (s17e, s17f), some caught 1-2 cycles after the tackle.
  const bool tackled = wm.tackled_now();
  const bool kicked = (wm.kicked_now() && wm.ball_kickable()) || tackled;
  // Seen this cycle or the last (a normal view sees every other cycle): still as good as ours.
  // Said by the nearest, and by anyone who sees it when nobody has told us of it for
  // kUntoldBall cycles: the nearest may have lost it (kicked past him, out of his cone), and
  // then every teammate who saw it kept quiet because he was not the nearest.
  const bool untold = ball.heard_age >= kUntoldBall;
  if (kicked || (ball.age <= 1 && (untold || world::nearest_teammate_to_ball(wm) == me))) {
    const auto next = wm.ball_next();
    BallReport b;
    b.pos = next.pos;
    b.vel = next.vel;
    // Our kick adds the server's kick noise (kick_rand, a few cm a cycle) to what we know.
    // A tackle's push is not in the estimate (it may fail): the report says so.
    b.sigma_class = tackled ? 3 : ball_sigma_class(ball.pos_sigma + (kicked ? 0.1 : 0.0));
    if (kicked && pass_receiver > 0 && pass_receiver != me) {
      b.pass_receiver = pass_receiver;
    } else {
      // The opponent seen now nearest to the ball: the one who threatens it.
      double best = 1e9;
      for (const auto& o : wm.opponents())
        if (o.unum > 0 && o.age == 0 && geom::dist(o.pos, ball.pos) < best)
          best = geom::dist(o.pos, ball.pos),
          b.player = HeardPlayer{false, o.unum, next_pos(o.pos, o.vel, decay_of(g, false, o.unum))};
    }
    return encode(b, max_len);
  }
  // The players we see now, nearest to the ball first (opponents before teammates at equal
  // distance), ourselves among them.
  struct Candidate {
    double score;
    HeardPlayer p;
  };
  std::vector<Candidate> c;
  const geom::Vec2 at = ball.known() ? ball.pos : wm.self().pos;
  const geom::Vec2 self = wm.self().pos;
  c.push_back({kSelfWeight * geom::dist(self, at),
               HeardPlayer{true, me, next_pos(self, wm.self().vel, g.self_type().player_decay)}});
  for (const auto* list : {&wm.opponents(), &wm.teammates()})
    for (const auto& p : *list) {
      if (p.unum <= 0 || p.age != 0 || geom::dist(p.pos, self) > kReportRange) continue;
      const double score = (p.teammate ? 1.1 : 1.0) * geom::dist(p.pos, at);
      c.push_back({score, HeardPlayer{p.teammate, p.unum, next_pos(p.pos, p.vel, decay_of(g, p.teammate, p.unum))}});
    }
  std::sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
  PlayersReport r;
  for (std::size_t i = 0; i < c.size() && r.players.size() < 3; ++i) r.players.push_back(c[i].p);
  return encode(r, max_len);
}

int attention_target(const world::WorldModel& wm) {
  if (!wm.ball().known()) return 0;
  const int me = wm.game().unum();
  const int nearest = world::nearest_teammate_to_ball(wm);
  if (nearest == me) return world::nearest_teammate_to_ball(wm, me);
  // Neither seen nor told of lately: the one we listen to does not see it either; the next
  // nearest, who then says it if he sees it (choose_say), every other cycle.
  if (wm.ball().info_age() >= kUntoldBall && wm.game().cycles_sensed() % 2 == 1) {
    const int second = world::nearest_teammate_to_ball(wm, nearest);
    if (second > 0 && second != me) return second;
  }
  return nearest;
}

}  // namespace parallax::comm
