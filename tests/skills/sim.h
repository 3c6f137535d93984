// A noise-free step loop for skill tests: the physics model applies the commands a skill returns
// (parsed back from their text, as the server would read them) to the player and the ball.
#pragma once

#include <string>
#include <vector>

#include "physics/ball_model.h"
#include "physics/player_model.h"
#include "rcss/commands.h"
#include "rcss/sexp.h"
#include "skills/context.h"

namespace parallax::test {

struct Sim {
  rcss::ServerParams sp;
  rcss::PlayerType type = rcss::default_player_type(rcss::ServerParams{});
  physics::PlayerState self;
  physics::BallState ball;
  std::vector<skills::Opponent> opponents;

  skills::SkillContext ctx() const { return skills::SkillContext{sp, type, self, ball, opponents, 3000}; }

  // One cycle: at most one body command (the first) and one turn_neck, then the step.
  void step(const std::vector<rcss::Command>& cmds) {
    physics::PlayerCommand pc;
    physics::Vec2 ball_accel = physics::Vec2::Zero();
    bool body_done = false;
    for (const rcss::Command& c : cmds) {
      const auto r = rcss::read_sexp(c.text);
      if (!r.value) continue;
      const rcss::SExp& e = *r.value;
      auto num = [&](std::size_t i) { return e.items.size() > i ? e.items[i].number().value_or(0.0) : 0.0; };
      const std::string_view h = e.head();
      if (h == "turn_neck" && !pc.neck_moment) pc.neck_moment = num(1);
      if (body_done || !c.is_body()) continue;
      body_done = true;
      if (h == "dash") {
        pc.action = physics::BodyAction::kDash;
        pc.power = num(1);
        pc.dir = num(2);
      } else if (h == "turn") {
        pc.action = physics::BodyAction::kTurn;
        pc.moment = num(1);
      } else if (h == "kick") {
        ball_accel = physics::kick_accel(sp, type, self, ball, num(1), num(2));
      }
    }
    self = physics::step_player(sp, type, self, pc);
    ball = physics::step_ball(sp, ball, ball_accel);
  }
  void step(const std::optional<rcss::Command>& c) {
    step(c ? std::vector<rcss::Command>{*c} : std::vector<rcss::Command>{});
  }
};

}  // namespace parallax::test
