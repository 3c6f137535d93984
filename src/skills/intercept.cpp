// Self intercept; see intercept.h.
#include "skills/intercept.h"

#include "skills/movement.h"

namespace parallax::skills {

physics::InterceptResult self_intercept(const SkillContext& ctx, const physics::InterceptOptions& opt) {
  const auto path = physics::ball_path(ctx.sp, ctx.ball, opt.max_cycles);
  return physics::intercept(ctx.sp, ctx.type, ctx.self, path, opt);
}

std::optional<rcss::Command> intercept(const SkillContext& ctx, const physics::InterceptOptions& opt) {
  const physics::InterceptResult r = self_intercept(ctx, opt);
  if (r.cycles <= 0) return std::nullopt;
  physics::PlayerCommand first = r.first;
  // The chase keeps the recovery threshold like any urgent run: full-power chases at the
  // threshold had cost our defenders effort (0.42 in one match) and recovery for the rest of the
  // half, which then made every run slow.
  if (first.action == physics::BodyAction::kDash && first.power > 0.0)
    first.power = sustainable_dash_power(ctx, first.power, true);
  return to_command(first);
}

}  // namespace parallax::skills
