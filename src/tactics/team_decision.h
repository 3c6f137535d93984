// The first team's decision for one cycle: set-play positioning, the nearest player chasing and
// kicking towards the opponent goal, the others in formation, the goalie guarding its goal.
// Reads a const world model and returns this cycle's commands; it sends nothing itself.
#pragma once

#include <vector>

#include "physics/intercept.h"
#include "rcss/commands.h"
#include "skills/movement.h"
#include "tactics/ball_search.h"
#include "tactics/defence.h"
#include "tactics/formation.h"
#include "tactics/goalie.h"
#include "tactics/on_ball.h"
#include "tactics/situation.h"
#include "world/world_model.h"

namespace parallax::tactics {

using geom::Vec2;

class TeamDecision {
 public:
  explicit TeamDecision(FormationSet formations) : formations_(std::move(formations)) {}

  std::vector<rcss::Command> decide(const world::WorldModel& wm);
  // Notable decisions since the last call (e.g. "intercept time T predicted N"), for the log.
  std::vector<std::string> take_events() { return std::move(events_); }
  // The teammate this cycle's kick passes to (0: no pass kicked this cycle), for the say.
  int pass_receiver() const { return pass_receiver_; }

 private:
  std::optional<rcss::Command> body_command(const world::WorldModel& wm);
  std::optional<rcss::Command> before_kick_off(const world::WorldModel& wm);
  std::optional<rcss::Command> our_set_play(const world::WorldModel& wm);
  std::optional<rcss::Command> their_set_play(const world::WorldModel& wm);
  std::optional<rcss::Command> play_on(const world::WorldModel& wm);
  std::optional<rcss::Command> goalie_play(const world::WorldModel& wm);
  // The goalie's restart in our area (goal kick, after his catch): goalie_with_ball's move and
  // wait, then the on-ball search's kick.
  std::optional<rcss::Command> goalie_restart(const world::WorldModel& wm);
  // With the ball: the chain search's first action (pass, dribble, shot, hold, kick into space).
  // `set_play`: a restart (or the rest of its kick sequence), where the taker may not touch the
  // ball again after a dash: no dribble, no hold.
  std::optional<rcss::Command> on_ball(const world::WorldModel& wm, bool set_play = false);
  std::optional<rcss::Command> position(const world::WorldModel& wm, Vec2 target);
  std::optional<rcss::Command> move_to(const world::WorldModel& wm, const Vec2& target, bool urgent);
  // The view policy's commands for the next see: change_view, turn_neck, change_focus (look.h,
  // view_policy.h); a wide sweep while the ball is lost.
  std::vector<rcss::Command> look_commands(const world::WorldModel& wm, const std::optional<rcss::Command>& body);
  // True when we are the teammate expected to reach the ball first.
  bool i_am_fastest(int* my_cycles) const;
  // How many teammates (the goalie aside) reach the ball before us; -1 when we cannot.
  int teammates_ahead(int* my_cycles) const;
  // A tackle when an opponent contests a ball we can win with high probability, or to deflect a
  // pass of theirs going by (deflect_pass), aimed by the ball race (tackle.h).
  std::optional<rcss::Command> tackle(const world::WorldModel& wm);
  // Runs the self-intercept skill; logs the prediction when an intercept starts.
  std::optional<rcss::Command> intercept(const world::WorldModel& wm, int predicted);
  // The teammate (or we) nearest to the ball, by unum.
  bool our_kickoff(const world::WorldModel& wm) const;

  // This cycle's formation (chosen in build_situation).
  const Formation& shape() const { return formations_.get(situation_.shape); }
  FormationSet formations_;
  Situation situation_;  // rebuilt every decision: intercept table, press, marks, lines
  GoalieMemory goalie_mem_;
  RunProfiles run_profiles_;  // per player type, for the on-ball search's ball race
  // A kick of several kicks under way (actions.h): finished instead of searching again (a new
  // choice from a half-kicked ball sent passes in directions nobody had chosen).
  struct KickIntent : KickSequence {
    int receiver = 0;  // unum of the pass's receiver, 0 for none
  };
  int pass_receiver_ = 0;
  int heard_receiver_ = 0;
  DefenceTask last_defence_task_ = DefenceTask::kZone;  // for the log: the task last logged
  int last_marked_ = -1;  // the receiver of a teammate's pass we heard of lately (0: none)
  KickIntent kick_intent_;
  long last_pass_cycle_ = -1000;  // when we last played a pass
  Vec2 support_spot_ = Vec2::Zero();  // the support spot last chosen (support.h), and when
  long support_cycle_ = -1000;
  int held_cycles_ = 0;         // our holds of the ball in a row, and the last one's cycle
  long last_hold_cycle_ = -1000;
  // The teammate who has just passed (0: none) and when we saw it: he is left out of who goes
  // for the ball while his pass travels, as he leaves it himself.
  int passer_unum_ = 0;
  long passer_cycle_ = -1000;
  void remember_passer(const world::WorldModel& wm);
  std::vector<std::string> events_;
  long last_intercept_cycle_ = -1000;
  rcss::PlayMode last_mode_;
  long mode_start_cycle_ = 0;
  // We took our side's last restart and nobody else has touched the ball since; whether we
  // dashed since the kick.
  bool taker_lock_ = false;
  bool taker_dashed_ = false;
  rcss::PlayMode lock_mode_;
  int last_body_turn_sign_ = 1;
  BallSearch ball_search_;
  skills::StaminaReserve reserve_;
  bool conceded_last_goal_ = false;
  int our_penalty_kicks_ = 0;  // shoot-out kicks of ours so far (the current one included)
};

}  // namespace parallax::tactics
