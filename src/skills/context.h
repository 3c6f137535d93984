// What a skill needs to decide this cycle's commands, as plain values: the world model fills it
// (self, ball, opponents) and the skills stay free of any world-model dependency.
#pragma once

#include <vector>

#include "physics/player_model.h"
#include "physics/state.h"
#include "rcss/commands.h"
#include "rcss/params.h"

namespace parallax::skills {

using geom::Vec2;
using physics::BallState;
using physics::PlayerState;

struct Opponent {
  Vec2 pos = Vec2::Zero();
  double kickable_area = 1.085;  // his type's, or the largest when unknown
};

struct SkillContext {
  const rcss::ServerParams& sp;
  const rcss::PlayerType& type;
  PlayerState self;                 // pos, vel, body, neck (relative), stamina, effort, ...
  BallState ball;
  std::vector<Opponent> opponents;
  int cycles_left_in_half = 3000;   // for the stamina policy
};

// A planned body command as the command to send.
rcss::Command to_command(const physics::PlayerCommand& c);

}  // namespace parallax::skills
