// What this player says this cycle and whose says he listens to first. One full message per
// team reaches each listener per cycle (hear_max 1), chosen at random among the speakers unless
// the listener attends to one; so the player every teammate attends to is the one nearest to the
// ball (by the speaker's and the listener's own world models alike), and he says the ball. A
// kicker always says the ball he has just kicked (and the receiver of a pass). Whoever sees the
// ball says it too when no teammate has told him of it for 2 cycles (the nearest has lost it).
// Everyone else says the numbered players he sees now, those nearest to the ball first, himself
// included.
#pragma once

#include <optional>
#include <string>

#include "comm/say_codec.h"
#include "world/world_model.h"

namespace parallax::comm {

// This cycle's message, after the commands are known to the world model (on_commands_sent):
// `pass_receiver` is the teammate a pass kicked this cycle goes to (0: none).
std::optional<std::string> choose_say(const world::WorldModel& wm, int pass_receiver);

// The teammate to attend to: the nearest to the ball other than us (he says the ball); when we
// are nearest, the second nearest. With the ball neither seen nor told of for 2 cycles, every
// other cycle the second nearest (the nearest has lost it; whoever sees it then says it).
// 0: nobody (attention off).
int attention_target(const world::WorldModel& wm);

}  // namespace parallax::comm
