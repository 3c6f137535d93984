// With the ball theirs, the fastest of us is not the only one to go for it: whoever gets to it
// within three cycles goes too (a dribbler near us is met, not followed), and a player farther
// away keeps his defensive task.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/server_messages.h"
#include "tactics/team_decision.h"
#include "world/vision_band.h"
#include "world/world_model.h"

namespace parallax::tactics {
namespace {

using test::make_see;
using test::parse;
using test::sb;

struct Seen {
  std::string team;
  int unum;
  geom::Vec2 pos;
};

// `see` with players added as the server prints near ones: ((p "team" unum) dist dir).
std::string with_players(std::string see, const geom::Vec2& me, double head, const std::vector<Seen>& players) {
  std::string add;
  for (const auto& p : players) {
    const geom::Vec2 r = p.pos - me;
    const double d = world::printed_distance(r.norm(), r.norm(), 0.1);
    const double dir = std::rint(geom::normalize_deg(geom::dir_deg(r) - head));
    char buf[96];
    std::snprintf(buf, sizeof buf, " ((p \"%s\" %d) %.1f %.0f)", p.team.c_str(), p.unum, d, dir);
    add += buf;
  }
  see.insert(see.size() - 1, add);
  return see;
}

// Whether our side back (4) at `me` starts an intercept in the first cycles: their 9 has the
// ball at our third and our 2 is nearer to it than we are.
bool goes_for_the_ball(const geom::Vec2& me) {
  const geom::Vec2 ball(-33.8, -10.0);
  world::WorldModel wm("Parallax");
  wm.on_message(parse("(init l 4 before_kick_off)"));
  wm.on_message(parse("(hear 0 referee play_on)"));
  TeamDecision decision(FormationSet::builtin());
  const std::vector<Seen> players{{"HELIOS", 9, ball + geom::Vec2(0.6, 0.0)},
                                  {"Parallax", 2, ball + geom::Vec2(0.0, -1.6)}};
  bool intercept = false;
  for (int t = 1; t <= 3; ++t) {
    wm.on_message(parse(sb(t)));
    wm.on_message(parse(with_players(make_see(t, me, 0.0, ball), me, 0.0, players)));
    const auto cmds = decision.decide(wm);
    wm.on_commands_sent(cmds);
    for (const auto& e : decision.take_events())
      if (e.rfind("intercept time", 0) == 0) intercept = true;
  }
  return intercept;
}

TEST(CloseChase, ASecondPlayerWithinThreeCyclesGoesForTheBallTheyHave) {
  EXPECT_TRUE(goes_for_the_ball(geom::Vec2(-36.0, -10.0)));   // 2.2 m from the ball
  EXPECT_FALSE(goes_for_the_ball(geom::Vec2(-44.0, -10.0)));  // 10 m away: his own task
}

}  // namespace
}  // namespace parallax::tactics
