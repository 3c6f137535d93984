// Kick skills: give the ball a target velocity in one, two or three kicks (keeping it inside the
// kickable area and away from opponents between kicks), stop it, hold it away from an
// approaching opponent, and the fastest kick in a direction. Plans use the noise-free model.
#pragma once

#include <optional>
#include <vector>

#include "skills/context.h"

namespace parallax::skills {

struct KickStep {
  double power = 0.0, dir = 0.0;  // the (kick power dir) command
  Vec2 ball_pos_after = Vec2::Zero();
  Vec2 ball_vel_after = Vec2::Zero();  // velocity right after the kick (before decay)
};

struct KickPlan {
  std::vector<KickStep> kicks;  // empty: no kick possible (ball not kickable)
  Vec2 achieved = Vec2::Zero();  // ball velocity after the last kick
  double error = 1e9;            // |achieved - target|
  bool ok = false;               // error within the requested tolerance

  std::optional<rcss::Command> first() const;
};

struct KickOptions {
  int max_kicks = 3;
  double tolerance = 0.05;     // m/cycle on the final velocity
  double safety_margin = 0.15; // keep intermediate balls this far inside the kickable area / off the body
  double opponent_reach = 1.0; // an opponent's one-cycle move added to his kickable area
};

// The plan with the fewest kicks that reaches `target_vel` within the tolerance, else the one
// that comes closest (so a too-fast target gives the fastest ball in that direction).
KickPlan plan_kick(const SkillContext& ctx, const Vec2& target_vel, const KickOptions& opt = {});

// This cycle's kick towards `target_vel`; nullopt when the ball is not kickable.
std::optional<rcss::Command> kick_to_velocity(const SkillContext& ctx, const Vec2& target_vel,
                                              const KickOptions& opt = {});

// Kill the ball's velocity (one kick, as much as possible).
std::optional<rcss::Command> stop_ball(const SkillContext& ctx);

// The fastest ball in global direction `dir` within opt.max_kicks kicks.
KickPlan fastest_kick(const SkillContext& ctx, double dir, const KickOptions& opt = {});

// Keep the ball: move it to the spot of the kickable area farthest from the opponents (and
// out of their reach), arriving there at rest relative to us next cycle as far as possible.
// nullopt when the ball is not kickable.
std::optional<rcss::Command> hold_ball(const SkillContext& ctx, const KickOptions& opt = {});

}  // namespace parallax::skills
