// Reference mode: with the server's fullstate on (server::fullstate_l/r), the player measures
// its world model against the truth every cycle without letting the truth reach any decision
// (GameState and WorldModel ignore fullstate messages). Errors are in metres, our frame.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "rcss/messages.h"
#include "world/world_model.h"

namespace parallax::world {

// The opponents that matter most to the decisions: those within this of the ball (m). The
// reference mode and the replay report score them apart.
inline constexpr double kNearBallRange = 20.0;

struct ReferenceErrors {
  int time = 0;
  double self = 0;
  std::optional<double> ball;  // nothing while the ball is unknown
  // Numbered tracks against the truth of that number: mean error and how many of the players
  // on the pitch we had a track of; near_ball: opponents within 20 m of the true ball.
  double mates = 0, opponents = 0, near_ball = 0;
  int mates_known = 0, mates_total = 0, opponents_known = 0, opponents_total = 0;
  int near_known = 0, near_total = 0;
};

ReferenceErrors compare_to_fullstate(const WorldModel& wm, const rcss::FullStateMsg& truth);

// Running means over the play-on cycles, for the player's statistics line.
class ReferenceSummary {
 public:
  void add(const ReferenceErrors& e);
  long cycles() const { return n_; }
  // "reference cycles N self S ball B (>5m P%) opponents O (known K%) near_ball ..."
  void print(std::ostream& out, const std::string& who) const;

 private:
  long n_ = 0, ball_n_ = 0, ball_far_ = 0;
  double self_ = 0, ball_ = 0, mates_ = 0, opps_ = 0, near_ = 0;
  long mates_n_ = 0, opps_n_ = 0, near_n_ = 0, mates_total_ = 0, opps_total_ = 0, near_total_ = 0;
};

// One line per cycle for the log: "reference T self ball opponents near_ball".
std::string reference_line(const ReferenceErrors& e);

}  // namespace parallax::world
