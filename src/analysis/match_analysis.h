// What happened in one match, read from the server's game log (the truth every cycle): touches,
// passes, dribbles, shots, goals with the touches that led to them, tackles, set plays, faults,
// possession and territory, per team and per player. Used by `parallax_match_report` and the
// batch runner. Coordinates are the log's global ones: the left team attacks +x.
//
// Definitions (documented in docs/match_report.md):
// - A touch is a successful kick (the player's kick counter rose), a successful tackle (the tackle
//   counter rose and the show has TACKLE without TACKLE_FAULT) or a successful catch (CATCH
//   without CATCH_FAULT). The ball was touched where it stood in the previous show.
// - A run is the touches of one player with nobody else touching in between. A run ends when
//   another player touches the ball or play stops (ball out, goal, offside, foul, ...).
// - Its last kick (or tackle) is a shot when the ball, left alone (decaying as the server moves it), crosses
//   the goal line it attacks within kShotWideMargin of a post; on target within the posts.
//   Otherwise it is a pass when the next touch is a teammate's (completed) or when the ball left
//   at kPassSpeed or faster (intercepted by an opponent, out, offside). A slower last kick taken by
//   an opponent is possession lost on the ball, not a pass.
// - A dribble is a run of two or more kicks over which the ball moved kDribbleLength or more.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "geom/vec2.h"
#include "replay/rcg_reader.h"

namespace parallax::analysis {

using geom::Vec2;

constexpr double kPassSpeed = 1.2;        // m/s: a faster last kick is a pass attempt
constexpr double kDribbleLength = 3.0;    // m the ball moves over a dribble's kicks
constexpr double kShotWideMargin = 2.0;   // m beyond a post still counted as a shot (off target)
constexpr double kGoalHalfWidth = 7.01;   // the posts (server goal_width / 2)
constexpr int kHeatBinsX = 42, kHeatBinsY = 28;  // 2.5 m cells over 105 x 68 m
// The defending measures of TeamStats (unpressed(), free_attackers()).
constexpr double kHolderRadius = 1.2, kPressRadius = 5.0;
constexpr double kDangerBall = 30.0, kDangerZone = 20.0, kMarkRadius = 3.0;

enum class TouchKind { kKick, kTackle, kCatch };
const char* to_string(TouchKind k);

struct Touch {
  int time = 0;
  char side = 'l';
  int unum = 0;
  TouchKind kind = TouchKind::kKick;
  Vec2 pos = Vec2::Zero();        // the ball where it was touched
  Vec2 pos_after = Vec2::Zero();  // the ball in the show after the touch (moved once)
  Vec2 vel_after = Vec2::Zero();  // and its velocity there
  Vec2 player_pos = Vec2::Zero();
  bool goalie = false;
};

enum class PassResult { kCompleted, kIntercepted, kOut, kOffside };
const char* to_string(PassResult r);

struct Pass {
  int time = 0, end_time = 0;
  char side = 'l';
  int from = 0, to = 0;  // to: the receiver (a teammate), 0 when not completed
  Vec2 from_pos = Vec2::Zero(), to_pos = Vec2::Zero();  // where it was kicked, touched or stopped
  double speed = 0.0;
  double length = 0.0;
  bool forward = false;  // ends further towards the goal the side attacks
  bool through = false;  // completed, received behind the opponents' last defender but one
  PassResult result = PassResult::kCompleted;
};

enum class ShotResult { kGoal, kSaved, kBlocked, kMissed, kOther };
const char* to_string(ShotResult r);

struct Shot {
  int time = 0;
  char side = 'l';
  int unum = 0;
  Vec2 pos = Vec2::Zero();
  double speed = 0.0;
  double cross_y = 0.0;  // where the free path crosses the goal line
  bool on_target = false;
  ShotResult result = ShotResult::kOther;
};

enum class DribbleEnd { kPass, kShot, kLost, kStopped };
const char* to_string(DribbleEnd e);

struct Dribble {
  int start_time = 0, end_time = 0;
  char side = 'l';
  int unum = 0;
  Vec2 start = Vec2::Zero(), end = Vec2::Zero();
  int kicks = 0;
  DribbleEnd end_kind = DribbleEnd::kStopped;
};

struct GoalDetail {
  int time = 0;
  char side = 'l';   // the scoring side
  int scorer = 0;    // its last toucher; for an own goal the defender who touched it last
  bool own_goal = false;
  Vec2 shot_pos = Vec2::Zero();
  std::vector<Touch> chain;  // the last touches before the goal, oldest first (at most 5)
};

struct PlayerStats {
  int unum = 0, type = -1;
  int touches = 0, passes = 0, passes_completed = 0, shots = 0, tackles = 0, tackles_won = 0;
  double distance = 0.0;  // metres covered in play (moves and teleports excluded)
  double stamina_end = 0.0;
};

struct TeamStats {
  std::string name;
  int goals = 0;
  double possession = 0.0;              // share of play-on cycles this side touched the ball last
  std::array<double, 3> territory{};    // share of play-on cycles with the ball in the side's own,
                                        // middle and attacking third
  int penalty_area_entries = 0;         // the ball enters the opponents' area in our possession
  int passes_attempted = 0, passes_completed = 0, passes_intercepted = 0, passes_out = 0,
      passes_offside = 0, passes_forward = 0, passes_backward = 0, through_passes = 0;
  double pass_length_mean = 0.0;        // completed passes
  int possession_lost = 0;              // slow last kicks taken by an opponent
  int dribbles = 0, dribbles_to_pass = 0, dribbles_to_shot = 0, dribbles_lost = 0,
      dribbles_stopped = 0;
  int shots = 0, shots_on_target = 0, shots_saved = 0, shots_blocked = 0, shots_missed = 0,
      shots_scored = 0;
  int tackles = 0, tackles_won = 0, tackles_lost = 0, fouls = 0;
  int tackles_kept = 0;  // won tackles whose next touch was the side's own (not the tackler's again)
  int offsides = 0, free_kick_faults = 0, back_passes = 0, catch_faults = 0, yellow_cards = 0,
      red_cards = 0;
  int set_play_timeouts = 0;  // the side's restarts not taken in time (followed by drop_ball)
  int catches = 0;
  // Defending, over play-on cycles (each side's own half and goal, x in the show's frame):
  // - unpressed: the share of the cycles an opponent has the ball (within kHolderRadius of it) in
  //   the side's own half with none of the side's field players within kPressRadius of the ball;
  // - free_attackers: with the ball within kDangerBall of the side's goal centre and an opponent
  //   nearest it, the opponents' field players (not that nearest one) within kDangerZone of the
  //   goal centre; the share of them with none of the side's field players within kMarkRadius.
  int holder_cycles = 0, unpressed_cycles = 0;
  int attacker_cycles = 0, free_attacker_cycles = 0;
  double unpressed() const { return holder_cycles > 0 ? double(unpressed_cycles) / holder_cycles : 0.0; }
  double free_attackers() const {
    return attacker_cycles > 0 ? double(free_attacker_cycles) / attacker_cycles : 0.0;
  }
  std::map<std::string, int> set_plays;  // restarts awarded to the side, by kind
  std::array<PlayerStats, 11> players{};
  std::vector<GoalDetail> goals_detail;
};

struct MatchAnalysis {
  std::string file;
  TeamStats left, right;
  int score_left = 0, score_right = 0;  // the log's last (team ...) line
  int play_on_cycles = 0;
  int last_time = 0;
  std::vector<Touch> touches;
  std::vector<Pass> passes;
  std::vector<Shot> shots;
  std::vector<Dribble> dribbles;
  // Ball position during play-on, kHeatBinsX x kHeatBinsY cells (x fastest), over all cycles and
  // while each side had the ball.
  std::vector<int> heat_all, heat_left, heat_right;
  std::vector<std::string> warnings;  // e.g. goals counted differently from the log's score

  TeamStats& team(char side) { return side == 'l' ? left : right; }
  const TeamStats& team(char side) const { return side == 'l' ? left : right; }
};

// The free path of a ball kicked from `pos` at `vel`: where it crosses x = `line_x` (nullopt when
// it stops or turns away first).
std::optional<double> free_path_crossing_y(Vec2 pos, Vec2 vel, double decay, double line_x);

MatchAnalysis analyse(const replay::RcgLog& log, const std::string& file = "");

}  // namespace parallax::analysis
