// What the referee and the parameter messages tell: side, number, play mode, score, time,
// parameters and every player's type. Filled from parsed messages only.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>

#include "rcss/messages.h"

namespace parallax::world {

class GameState {
 public:
  explicit GameState(std::string team_name = "Parallax") : team_name_(std::move(team_name)) {}

  // Updates from one message; returns true when the message changed the play mode.
  bool on_message(const rcss::Message& msg);

  const std::string& team_name() const { return team_name_; }
  rcss::Side side() const { return side_; }
  int unum() const { return unum_; }
  bool goalie() const { return goalie_; }
  void set_goalie(bool g) { goalie_ = g; }
  // The (reconnect SIDE MODE) reply carries no number: the reconnecting player knows it.
  void set_unum(int unum) { unum_ = unum; }
  bool connected() const { return unum_ > 0 || coach_; }

  const rcss::PlayMode& play_mode() const { return play_mode_; }
  int time() const { return time_; }
  // Cycles sensed so far, counting stoppage cycles (time() freezes in those).
  long cycles_sensed() const { return cycles_sensed_; }
  int our_score() const { return our_score_; }
  int their_score() const { return their_score_; }

  const rcss::ServerParams& server() const { return server_; }
  const rcss::PlayerParams& player_params() const { return player_params_; }
  // Type by id; type 0 (the defaults) when the id is unknown.
  const rcss::PlayerType& player_type(int id) const;
  // Type ids of our players (index 1..11; 0 unused) and theirs; -1 means unknown.
  int our_type_id(int unum) const { return valid(unum) ? our_types_[unum] : 0; }
  int their_type_id(int unum) const { return valid(unum) ? their_types_[unum] : -1; }
  const rcss::PlayerType& self_type() const { return player_type(our_type_id(unum_)); }

  // True for play modes in which we own the ball (our restart).
  bool our_set_play() const { return play_mode_.is_set_play_for(side_); }
  bool their_set_play() const { return play_mode_.is_set_play_for(rcss::opposite(side_)); }

 private:
  static bool valid(int unum) { return unum >= 1 && unum <= 11; }
  void on_referee(const std::string& word);

  std::string team_name_;
  rcss::Side side_ = rcss::Side::kLeft;
  int unum_ = 0;
  bool goalie_ = false;
  bool coach_ = false;
  rcss::PlayMode play_mode_{rcss::PlayModeKind::kBeforeKickOff, std::nullopt};
  int time_ = 0;
  long cycles_sensed_ = 0;
  int our_score_ = 0, their_score_ = 0;
  rcss::ServerParams server_;
  rcss::PlayerParams player_params_;
  std::map<int, rcss::PlayerType> types_;
  rcss::PlayerType default_type_;
  std::array<int, 12> our_types_{};
  std::array<int, 12> their_types_{-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
};

}  // namespace parallax::world
