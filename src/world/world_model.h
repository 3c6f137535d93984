// The world model every decision reads: game state, self, ball and players in our own frame.
// It is fed parsed messages and the commands we sent, never sockets, so a recorded log replays
// through exactly this code.
#pragma once

#include <vector>

#include "rcss/commands.h"
#include "rcss/messages.h"
#include "world/game_state.h"
#include "world/objects.h"

namespace parallax::world {

class WorldModel {
 public:
  explicit WorldModel(std::string team_name = "Parallax") : game_(std::move(team_name)) {}

  void on_message(const rcss::Message& msg);
  // The commands sent this cycle, so the next cycle's prediction knows what we did.
  void on_commands_sent(const std::vector<rcss::Command>& cmds);

  const GameState& game() const { return game_; }
  GameState& game() { return game_; }
  const SelfState& self() const { return self_; }
  const BallState& ball() const { return ball_; }
  const std::vector<PlayerState>& teammates() const { return teammates_; }
  const std::vector<PlayerState>& opponents() const { return opponents_; }
  // Time of the last see that was processed (-1 before the first).
  int last_see_time() const { return last_see_time_; }
  long last_see_cycle() const { return last_see_cycle_; }

  // True when the ball is within our kickable area.
  bool ball_kickable() const;

 private:
  void on_sense_body(const rcss::SenseBodyMsg& sb);
  void on_see(const rcss::SeeMsg& see);
  void update_ball(const rcss::SeeMsg& see);
  void update_players(const rcss::SeeMsg& see);
  bool flip() const { return game_.side() == rcss::Side::kRight; }
  Vec2 relative_velocity(const rcss::Polar& rel) const;

  GameState game_;
  SelfState self_;
  BallState ball_;
  std::vector<PlayerState> teammates_, opponents_;
  int last_see_time_ = -1;
  long last_see_cycle_ = -1;
  double last_turn_moment_ = 0;
  bool turned_ = false;
};

}  // namespace parallax::world
