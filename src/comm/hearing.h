// What a heard teammate's say does to the world model: the ball, players and a pass announced
// by a Parallax teammate become regions that the denoiser intersects with its own (see
// say_codec.h for the contents). The live player and the recorded-match replay both call this,
// so replays hear what the player heard.
#pragma once

#include "rcss/messages.h"
#include "world/world_model.h"

namespace parallax::comm {

// 1-sigma errors the listener gives heard players: the speaker's estimate of a player he sees
// now, moved one cycle on, and the codec's step.
// Measured on a match's heard messages against the truth: opponents 0.49 m median, 0.69 mean.
inline constexpr double kHeardPlayerSigma = 0.6;

// Applies `h` when it is a decodable say of one of our teammates; returns whether it was.
bool apply_heard(const rcss::HearMsg& h, world::WorldModel& wm);

}  // namespace parallax::comm
