// The player's mind without any I/O: feeds parsed messages to the world model and asks the
// decision for this cycle's commands, keeping at most one body command per cycle.
#pragma once

#include <vector>

#include "rcss/commands.h"
#include "rcss/messages.h"
#include "tactics/team_decision.h"
#include "world/world_model.h"

namespace parallax::agent {

class PlayerAgent {
 public:
  // `communicate`: say what we know each cycle and apply what teammates say (comm/).
  PlayerAgent(world::WorldModel world, tactics::FormationSet formation, bool communicate = true)
      : world_(std::move(world)), decision_(std::move(formation)), communicate_(communicate) {}

  void on_message(const rcss::Message& msg);
  // This cycle's commands (at most one body command), already noted in the world model.
  std::vector<rcss::Command> decide();

  // Notable decisions of the last decide(), for the log.
  std::vector<std::string> take_events() { return decision_.take_events(); }

  const world::WorldModel& world() const { return world_; }
  world::WorldModel& world() { return world_; }
  // Cycles between two sees for the current view width (v18 synchronous see).
  int see_interval() const { return see_interval_; }

 private:
  world::WorldModel world_;
  tactics::TeamDecision decision_;
  int see_interval_ = 2;
  bool communicate_ = true;
  int attention_ = 0;  // the teammate we attend to (0: none)
};

// Keeps the first body command and drops the others: the server would ignore them anyway, and
// two body commands in one datagram show a decision bug.
std::vector<rcss::Command> keep_one_body_command(std::vector<rcss::Command> cmds);

}  // namespace parallax::agent
