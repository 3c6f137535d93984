// The self-intercept skill: find the earliest cycle at which we can reach the ball's path (the
// same search the intercept table uses) and execute the first command of that plan.
#pragma once

#include <optional>

#include "physics/intercept.h"
#include "skills/context.h"

namespace parallax::skills {

// The plan for us; cycles -1 when the ball cannot be reached within opt.max_cycles.
physics::InterceptResult self_intercept(const SkillContext& ctx, const physics::InterceptOptions& opt = {});

// This cycle's body command; nullopt when the ball is already kickable (kick instead) or out of
// reach (then the caller decides, e.g. go to the ball's resting point).
// A dash never takes the stamina to the recovery threshold (sustainable_dash_power, urgent).
std::optional<rcss::Command> intercept(const SkillContext& ctx, const physics::InterceptOptions& opt = {});

}  // namespace parallax::skills
