// A kick the server refused (its kick count did not rise: the ball was out of reach) is not
// repeated at the same estimate: the player steps at the ball until a see shows where it is.
#include <gtest/gtest.h>

#include "support/server_messages.h"
#include "tactics/team_decision.h"
#include "world/world_model.h"

namespace parallax::tactics {
namespace {

using test::has;
using test::make_see;
using test::parse;
using test::sb;

TEST(RefusedKick, ThePlayerStepsAtTheBallInsteadOfKickingAgain) {
  const geom::Vec2 me(-10.0, 5.0), ball = me + geom::Vec2(0.9, 0.0);
  world::WorldModel wm("Parallax");
  wm.on_message(parse("(init l 7 play_on)"));
  TeamDecision decision(FormationSet::builtin());
  int t = 1;
  for (; t <= 3; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(make_see(t, me, 0.0, ball)));
    wm.on_commands_sent({});
  }
  wm.on_message(parse(sb(t)));
  wm.on_message(parse(make_see(t, me, 0.0, ball)));
  ASSERT_TRUE(wm.ball_kickable());
  const auto first = decision.decide(wm);
  ASSERT_TRUE(has(first, rcss::CommandKind::kKick));
  wm.on_commands_sent(first);
  // Next cycle: the kick count is still 0 and no see has come.
  wm.on_message(parse(sb(++t)));
  ASSERT_TRUE(wm.kick_failed());
  const auto next = decision.decide(wm);
  EXPECT_FALSE(has(next, rcss::CommandKind::kKick));
  EXPECT_TRUE(has(next, rcss::CommandKind::kDash));
}

}  // namespace
}  // namespace parallax::tactics
