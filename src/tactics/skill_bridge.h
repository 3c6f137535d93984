// Translates the world model into the skills' plain inputs (SkillContext, intercept rows), so
// skills and physics stay free of any world-model dependency.
#pragma once

#include <vector>

#include "physics/intercept.h"
#include "skills/context.h"
#include "world/world_model.h"

namespace parallax::tactics {

skills::SkillContext make_skill_context(const world::WorldModel& wm);

// An opponent's type: his own when the coach or a see told us, else the fastest type (erring
// towards "he gets there first").
const rcss::PlayerType& opponent_type(const world::WorldModel& wm, int unum);

// Our own state as the physics model takes it.
physics::PlayerState self_state(const world::WorldModel& wm);

// Every player the world model knows, for the intercept table; self first.
std::vector<physics::InterceptPlayer> intercept_players(const world::WorldModel& wm,
                                                        int max_age = 10);

}  // namespace parallax::tactics
