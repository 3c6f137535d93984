// Movement skills: go to a point by the fastest turn/dash sequence (or omni-directional dash),
// arrive and stop, face a point or direction, point the neck, and a dash power that keeps
// enough stamina for the rest of the half. Each returns only this cycle's command.
#pragma once

#include <optional>

#include "skills/context.h"

namespace parallax::skills {

// A plan that dashes now is chosen over one that turns first when at most this many cycles
// slower (physics::ReachOptions::turn_slack): the points players go to move as they go.
constexpr int kGoToTurnSlack = 1;

// The cycles go_to_point plans ahead; farther targets get the greedy step (reach_command, kAuto).
// The spots players go to move every cycle, and a live profile had 40 % of a player's time in
// these simulations.
constexpr int kGoToHorizon = 40;

// Body command that moves towards `target`; nullopt when already within `tolerance`.
// `max_power` caps the dash (see sustainable_dash_power).
std::optional<rcss::Command> go_to_point(const SkillContext& ctx, const Vec2& target,
                                         double tolerance, double max_power = 100.0);
// Cycles go_to_point will need (model, no noise); -1 beyond kGoToHorizon cycles.
int go_to_point_cycles(const SkillContext& ctx, const Vec2& target, double tolerance,
                       double max_power = 100.0);

// A dash that cancels the current velocity (as far as one dash can); nullopt when at rest.
std::optional<rcss::Command> stop(const SkillContext& ctx);

// Turn so that the body faces `point` (as seen from where inertia takes us) or `dir` (global).
// nullopt when already facing within `tolerance_deg`. Large turns at speed take several cycles.
std::optional<rcss::Command> face_point(const SkillContext& ctx, const Vec2& point,
                                        double tolerance_deg = 1.0);
std::optional<rcss::Command> face_direction(const SkillContext& ctx, double dir,
                                            double tolerance_deg = 1.0);

// turn_neck so that the head looks at `point` after this cycle's body command. `next_body` is
// the body angle the body command will leave (use the current body if only turning the neck).
std::optional<rcss::Command> turn_neck_to(const SkillContext& ctx, const Vec2& point,
                                          double next_body);

// The dash power to use when `wanted` is asked for: full power while stamina is plentiful; never
// below the recovery threshold (where recovery is lost for the rest of the half) unless
// `urgent`; and spread the remaining capacity over the cycles left in the half.
// `recovering` (StaminaReserve): a dash that is not urgent is held to half of what one cycle
// gives back, so the stamina climbs back while the moves that can wait wait.
double sustainable_dash_power(const SkillContext& ctx, double wanted, bool urgent = false,
                              bool recovering = false);

// When moves that can wait hold back (a hysteresis, like HELIOS base's recover mode): on below
// kReserveOn of stamina_max, off again above kReserveOff. Matches: our defenders spent 20-50 %
// of the cycles with the ball in our half within 200 of the recovery threshold, where even an
// urgent run gets a dash of about 45 (half speed), because positioning ran at full power.
constexpr double kReserveOn = 0.5, kReserveOff = 0.7;
class StaminaReserve {
 public:
  void update(double stamina, double stamina_max);
  bool recovering() const { return recovering_; }

 private:
  bool recovering_ = false;
};

}  // namespace parallax::skills
