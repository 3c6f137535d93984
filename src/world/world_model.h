// The world model every decision reads: game state, self, ball and players in our own frame.
// It is fed parsed messages and the commands we sent, never sockets, so a recorded log replays
// through exactly this code. The estimator (B0 or the denoiser) is chosen by WorldModelConfig.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "rcss/commands.h"
#include "rcss/messages.h"
#include "world/clone_ptr.h"
#include "world/game_state.h"
#include "world/objects.h"
#include "world/reach_table.h"
#include "world/self_localizer.h"
#include "world/track_filter.h"

namespace parallax::world {

struct WorldModelConfig {
  Estimator estimator = Estimator::kDenoiser;
  int forget_player_after = 30;  // cycles unseen before a player track is dropped
};

class WorldModel {
 public:
  explicit WorldModel(std::string team_name = "Parallax", WorldModelConfig config = {});
  WorldModel(const WorldModel&) = default;
  WorldModel& operator=(const WorldModel&) = default;
  WorldModel(WorldModel&&) = default;
  WorldModel& operator=(WorldModel&&) = default;

  void on_message(const rcss::Message& msg);
  // The commands sent this cycle, so the next cycle's prediction knows what we did.
  void on_commands_sent(const std::vector<rcss::Command>& cmds);

  // Communication hooks: a heard ball or player position (our frame) with its 1-sigma error.
  void hear_ball(const Vec2& pos, double sigma, const std::optional<Vec2>& vel = std::nullopt);
  void hear_player(bool teammate, int unum, const Vec2& pos, double sigma);
  // A teammate announced a pass to `receiver` (heard this cycle).
  void hear_pass(int receiver);
  // The receiver of a pass heard in the last `max_age` cycles of play, if any.
  std::optional<int> heard_pass_receiver(int max_age = 15) const;
  // The ball's state at the next cycle as the server will step it, with the kick we sent this
  // cycle (what we tell teammates: they hear it then).
  struct BallNext {
    Vec2 pos{0, 0}, vel{0, 0};
  };
  BallNext ball_next() const;
  // True when the commands sent this cycle include a kick.
  bool kicked_now() const { return sent_kick_; }
  // A tackle sent this cycle (it may fail: the ball estimate is not moved by it).
  bool tackled_now() const { return sent_tackle_; }

  const WorldModelConfig& config() const { return config_; }
  const GameState& game() const { return game_; }
  GameState& game() { return game_; }
  const SelfState& self() const { return self_; }
  const BallState& ball() const { return ball_; }
  const std::vector<PlayerState>& teammates() const { return teammates_; }
  const std::vector<PlayerState>& opponents() const { return opponents_; }
  // Uncertainty regions (our frame); empty polygons when unknown.
  geom::ConvexPolygon ball_region() const;
  geom::ConvexPolygon player_region(bool teammate, int unum) const;
  // Time of the last see that was processed (-1 before the first).
  int last_see_time() const { return last_see_time_; }
  long last_see_cycle() const { return last_see_cycle_; }
  // True when the ball was seen in the see of the current cycle.
  bool ball_seen_now() const { return ball_.age == 0; }

  // The view width the last sense_body reported.
  rcss::ViewWidth view_width() const { return view_width_; }
  // True while our last tackle freezes our body commands (the last sense_body's tackle expires):
  // the server ignores them until it runs out.
  bool tackle_frozen() const { return last_sb_ && last_sb_->tackle.expires > 0; }

  // True when the ball is within our kickable area; false from a kick the server did not carry out
  // (the sense_body's kick count did not rise: the ball was out of reach) until the ball is seen.
  bool ball_kickable() const;
  // Our kick of the last cycle failed and the ball has not been seen since.
  bool kick_failed() const { return kick_failed_; }

  // True once the server confirmed (gaussian_see) with "(ok gaussian_see)": from then on ball,
  // player and flag distances are read as gaussian samples (vision_band.h). The server cannot
  // switch back, so neither does this (a new init does: it is a new player).
  bool gaussian_see() const { return gaussian_see_; }

 private:
  struct Track {
    PlayerState state;
    ClonePtr<TrackFilter> filter;
    bool updated = false;  // by the current see
    int seen_age = 1000;   // cycles since seen (state.age also counts what we heard)
  };

  void on_sense_body(const rcss::SenseBodyMsg& sb);
  void on_see(const rcss::SeeMsg& see);
  void update_self(const rcss::SeeMsg& see);
  void update_ball(const rcss::SeeMsg& see);
  void update_players(const rcss::SeeMsg& see);
  void check_view_cone();
  // The referee moved the ball (a restart): move the estimate with it.
  void follow_referee();
  void refresh_public();
  Sighting make_sighting(const rcss::Polar& rel) const;
  // gaussian_see's flag model for our own type and the focus point, for the localiser.
  FlagGaussian flag_gaussian() const;
  // `collided`: this step's sense_body reports us colliding with the ball.
  Motion ball_motion(bool collided = false) const;
  Motion player_motion(const Track& t) const;
  const ReachTable& reach(int type_id);
  const ReachTable* reach_ptr(int type_id) const;
  bool flip() const { return game_.side() == rcss::Side::kRight; }
  bool frozen() const { return game_.play_mode().kind == rcss::PlayModeKind::kBeforeKickOff; }

  WorldModelConfig config_;
  GameState game_;
  SelfState self_;
  SelfLocalizer localizer_;
  AngleBand head_band_;  // the head interval the next see starts from
  BallState ball_;
  ClonePtr<TrackFilter> ball_filter_;
  std::vector<Track> mates_, opps_;
  std::vector<PlayerState> teammates_, opponents_;
  std::map<int, ReachTable> reach_;
  ReachTable default_reach_;
  int last_see_time_ = -1;
  long last_see_cycle_ = -1;
  // Counters and commands of the previous cycle, to know what changed the body and the neck.
  std::optional<rcss::SenseBodyMsg> last_sb_;
  std::optional<double> sent_turn_, sent_neck_;
  bool sent_kick_ = false;
  bool sent_tackle_ = false;
  bool touched_last_step_ = false;  // we kicked, tackled or collided with the ball in the last step
  std::optional<Vec2> sent_kick_accel_;  // our kick's push, for the next ball prediction
  bool kick_failed_ = false;
  Vec2 last_disp_rel_{0, 0};  // this cycle's dead-reckoned displacement, head frame
  double disp_head_ = 0;      // head used for it
  double view_angle_ = 120;
  rcss::ViewWidth view_width_ = rcss::ViewWidth::kNormal;
  std::optional<rcss::Side> catch_side_;  // a goalie of this side caught the ball
  bool gaussian_see_ = false;
  int heard_pass_receiver_ = 0;
  long heard_pass_cycle_ = -1000;
};

// The teammate (by number, ourselves included) nearest to the ball estimate, of us and the
// numbered teammates seen in the last 5 cycles; `except` is left out (0: nobody), goalies too
// unless `include_goalie`. Ties within 1 cm go to the lower number. When nobody else qualifies:
// our own number, or 0 when we are `except`.
int nearest_teammate_to_ball(const WorldModel& wm, int except = 0, bool include_goalie = true);

}  // namespace parallax::world
