// Self intercept; see intercept.h.
#include "skills/intercept.h"

namespace parallax::skills {

physics::InterceptResult self_intercept(const SkillContext& ctx, const physics::InterceptOptions& opt) {
  const auto path = physics::ball_path(ctx.sp, ctx.ball, opt.max_cycles);
  return physics::intercept(ctx.sp, ctx.type, ctx.self, path, opt);
}

std::optional<rcss::Command> intercept(const SkillContext& ctx, const physics::InterceptOptions& opt) {
  const physics::InterceptResult r = self_intercept(ctx, opt);
  if (r.cycles <= 0) return std::nullopt;
  return to_command(r.first);
}

}  // namespace parallax::skills
