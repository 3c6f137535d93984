// One server step for a player: dash (v19 two-leg model), turn with inertia, turn_neck, stamina
// and the move/decay integration. Each function mirrors one piece of rcssserver's player.cpp/leg.cpp
// so the skills can plan with the same numbers the server will use.
#pragma once

#include <optional>

#include "physics/state.h"
#include "rcss/params.h"

namespace parallax::physics {

using rcss::PlayerType;
using rcss::ServerParams;

// Dash power and direction as the server normalises them (clamped, direction rounded to the step).
double clamp_dash_power(const ServerParams& sp, double power);
double clamp_dash_dir(const ServerParams& sp, double dir);
// The fraction of the dash that survives dashing at `dir` degrees off the body (1 forward,
// side_dash_rate sideways, back_dash_rate straight back).
double dash_dir_rate(const ServerParams& sp, double dir);

// One leg's command; a normal `(dash P D)` drives both legs with the same values.
struct LegDash {
  double power = 0.0;
  double dir = 0.0;
};

struct DashEffect {
  Vec2 accel = Vec2::Zero();  // added to the velocity before the step's caps
  double consumed = 0.0;      // stamina taken
  double omega_deg = 0.0;     // body rotation of an asymmetric dash (before its noise)
  bool rotates = false;       // the server turns the body only when the left leg dashed
};

// The effect of the legs' dashes at the start of the step (Player::applyDashEffect).
DashEffect dash_effect(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                       std::optional<LegDash> left, std::optional<LegDash> right);
// `(dash power dir)`: both legs.
DashEffect dash_effect(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                       double power, double dir = 0.0);
// Acceleration of a full-stamina dash of `power` at `dir` (the planning shortcut).
Vec2 dash_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& s, double power,
                double dir = 0.0);
// The same with the dash's unit vector, polar(1, s.body + clamp_dash_dir(sp, dir)), already at
// hand (the planners' inner loops have it): the same numbers, bit for bit, without its sine and
// cosine.
Vec2 dash_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& s, double power,
                double dir, const Vec2& unit);
// The power that yields an acceleration of `accel` along `dir`, unclamped.
double dash_power_for_accel(const ServerParams& sp, const PlayerType& type, const PlayerState& s,
                            double accel, double dir = 0.0);

// The body turn a `(turn moment)` produces without noise; the server multiplies it by
// (1 + U(-player_rand, player_rand)).
double turn_angle(const ServerParams& sp, const PlayerType& type, const Vec2& vel, double moment);
// The moment needed to turn by `angle` (may exceed maxmoment: then the turn is not possible at once).
double turn_moment_for(const PlayerType& type, const Vec2& vel, double angle);
// The largest turn possible this cycle at this speed.
double max_turn_angle(const ServerParams& sp, const PlayerType& type, const Vec2& vel);
// The neck angle after `(turn_neck moment)`: no noise, clamped to the neck range.
double neck_after(const ServerParams& sp, double neck, double moment);

// Stamina, effort, recovery and capacity after the end-of-step update (Player::updateStamina).
void update_stamina(const ServerParams& sp, const PlayerType& type, PlayerState& s);

// The velocity after accel and the speed cap, before noise (what the noise is proportional to).
Vec2 velocity_before_noise(const ServerParams& sp, const PlayerType& type, const Vec2& vel,
                           const Vec2& accel);
// Moves the player one step without noise: accel cap, speed cap, pos += vel, vel *= decay.
void move_player(const ServerParams& sp, const PlayerType& type, PlayerState& s, const Vec2& accel);

// The noise-free effect of one cycle's commands on a player, stamina included.
enum class BodyAction { kNone, kDash, kTurn };
struct PlayerCommand {
  BodyAction action = BodyAction::kNone;
  double power = 0.0;  // dash power
  double dir = 0.0;    // dash direction
  double moment = 0.0; // turn moment
  std::optional<double> neck_moment;
};
PlayerState step_player(const ServerParams& sp, const PlayerType& type, PlayerState s,
                        const PlayerCommand& cmd);

}  // namespace parallax::physics
