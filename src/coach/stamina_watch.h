// The coach's estimate of each teammate's stamina, effort, recovery and stamina capacity. The
// online coach sees every player's velocity and body every cycle (see_global) but not his
// stamina: the dash that made each cycle's change of velocity is inferred (accel =
// v_now / decay - v_before, along the body and rounded dash directions), charged as the server
// charges a dash, and the server's end-of-cycle stamina update is run (physics::update_stamina).
// Everyone recovers fully at each half's kick-off and on a substitution (rcssserver
// stadium.cpp recoveryPlayers, player.cpp substitute).
#pragma once

#include <array>

#include "physics/state.h"
#include "rcss/params.h"

namespace parallax::coach {

struct SeenMate {
  int unum = 0;
  geom::Vec2 vel = geom::Vec2::Zero();  // after decay, as see_global gives it
  double body = 0.0;                    // global degrees
};

// True for a kick-off that starts a half of normal time (the server restores everyone then, not
// at the kick-offs after goals): at time 0 or within 2 cycles after a half's length.
inline bool half_kick_off(int time, int half_cycles) {
  return half_cycles > 0 && time < 2 * half_cycles && time % half_cycles <= 2 && time / half_cycles <= 1;
}

class StaminaWatch {
 public:
  // One cycle's sight of our players at game time `time`; repeated times are ignored, skipped
  // cycles count as rest.
  void observe(const rcss::ServerParams& sp, int time, const SeenMate& mate, const rcss::PlayerType& type);
  // Full stamina again: the half's kick-off (all) or a substitution (one).
  void recover_all(const rcss::ServerParams& sp, const rcss::PlayerType& type, int unum);
  const physics::PlayerState& estimate(int unum) const { return est_[index(unum)].state; }
  // The dash power inferred for the last cycle.
  double last_power(int unum) const { return est_[index(unum)].last_power; }

 private:
  static std::size_t index(int unum) { return unum < 1 || unum > 11 ? 0 : static_cast<std::size_t>(unum); }
  struct Mate {
    physics::PlayerState state;
    int time = -1;
    geom::Vec2 vel = geom::Vec2::Zero();
    double body = 0.0;
    double last_power = 0.0;
  };
  std::array<Mate, 12> est_{};
};

// The dash power that explains a change of velocity `accel` (before the decay) for a body
// facing `body` degrees, moving at `speed_before` (the last step's speed): the change's part
// along the nearest dash direction the server allows; 0 for a change within what the movement
// noise makes.
double inferred_dash_power(const rcss::ServerParams& sp, const rcss::PlayerType& type, double effort,
                           const geom::Vec2& accel, double body, double speed_before);

}  // namespace parallax::coach
