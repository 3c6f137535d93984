#include "agent/player_agent.h"

#include <gtest/gtest.h>

#include "rcss/parser.h"

namespace parallax::agent {
namespace {

int body_count(const std::vector<rcss::Command>& cmds) {
  int n = 0;
  for (const auto& c : cmds) n += c.is_body();
  return n;
}

TEST(KeepOneBodyCommand, KeepsTheFirstBodyAndNeckCommand) {
  namespace cmd = rcss::cmd;
  const auto out = keep_one_body_command(
      {cmd::turn_neck(10), cmd::dash(100), cmd::kick(50, 0), cmd::turn_neck(20), cmd::turn(30),
       cmd::change_view(rcss::ViewWidth::kWide)});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].text, "(turn_neck 10)");
  EXPECT_EQ(out[1].text, "(dash 100)");
  EXPECT_EQ(out[2].kind, rcss::CommandKind::kChangeView);
}

void feed(PlayerAgent& agent, const std::string& line) {
  const auto r = rcss::parse_message(line);
  ASSERT_TRUE(r.ok()) << r.warning;
  agent.on_message(*r.message);
}

// A short scripted conversation: init, a see in before_kick_off, then play_on.
TEST(PlayerAgent, MovesBeforeKickOffAndActsEveryPlayOnCycle) {
  PlayerAgent agent(world::WorldModel("Parallax"), tactics::FormationSet::builtin());
  feed(agent, "(init l 9 before_kick_off)");
  feed(agent,
       "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
       "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
       "(change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) "
       "(count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) "
       "(focus_point 0 0))");
  auto cmds = agent.decide();
  ASSERT_EQ(body_count(cmds), 1);
  EXPECT_EQ(cmds[0].kind, rcss::CommandKind::kMove);
  // Standing at the kick-off position (-1, -18) facing +x, seeing flags, the ball at (5, -15)
  // and the right touch line straight ahead.
  feed(agent,
       "(see 0 ((f r t) 55.8 -17) ((f g r t) 54.6 12) ((f p r t) 37.1 -3) ((g r) 56.4 19) "
       "((b) 6.7 27 0 0) ((l r) 53.5 90))");
  feed(agent, "(hear 0 referee play_on)");
  for (int t = 1; t <= 5; ++t) {
    feed(agent, "(sense_body " + std::to_string(t) +
                    " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
                    "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 1) "
                    "(change_view 0) (change_focus 0) (arm (movable 0) (expires 0) (target 0 0) "
                    "(count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) "
                    "(collision none) (foul (charged 0) (card none)) (focus_point 0 0))");
    cmds = agent.decide();
    EXPECT_EQ(body_count(cmds), 1) << "cycle " << t;
  }
  EXPECT_TRUE(agent.world().self().localized);
  EXPECT_NEAR(agent.world().self().pos.x(), -1.0, 1.0);
  EXPECT_NEAR(agent.world().self().pos.y(), -18.0, 1.0);
}

}  // namespace
}  // namespace parallax::agent
