// Interception: the predicted cycles equal what the simulated player needs when he executes the
// intercept skill every cycle; the table ranks players.
#include <gtest/gtest.h>

#include <random>

#include "physics/intercept.h"
#include "skills/intercept.h"
#include "skills/sim.h"

namespace parallax::skills {
namespace {

using test::Sim;

rcss::PlayerType random_type(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  rcss::PlayerType t = rcss::default_player_type(rcss::ServerParams{});
  const double d1 = -0.1 + 0.2 * u(rng);
  t.player_decay = 0.4 + d1;
  t.inertia_moment = 5.0 + 25.0 * d1;
  const double d2 = -0.0012 + 0.002 * u(rng);
  t.dash_power_rate = 0.006 + d2;
  t.kickable_margin = 0.6 + 0.2 * u(rng);
  return t;
}

TEST(Intercept, PredictionEqualsTheCyclesTheSimulatedPlayerNeeds) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int reached = 0, equal = 0;
  for (int i = 0; i < 200; ++i) {
    Sim sim;
    sim.type = random_type(rng);
    sim.self.pos = Vec2(10 * u(rng), 10 * u(rng));
    sim.self.vel = Vec2(0.2 * u(rng), 0.2 * u(rng));
    sim.self.body = 180 * u(rng);
    sim.ball.pos = Vec2(10 * u(rng), 10 * u(rng));
    sim.ball.vel = geom::polar(0.5 + 1.0 * (u(rng) + 1.0), 180 * u(rng));
    const physics::InterceptResult pred = self_intercept(sim.ctx());
    if (pred.cycles < 0) continue;
    ++reached;
    const double radius = sim.type.kickable_area(sim.sp) - physics::InterceptOptions{}.control_buffer;
    int actual = -1;
    for (int n = 0; n <= 60; ++n) {
      if ((sim.ball.pos - sim.self.pos).norm() <= radius) {
        actual = n;
        break;
      }
      sim.step(intercept(sim.ctx()));
    }
    // Never later than predicted; re-planning each cycle may occasionally find a cycle sooner.
    ASSERT_GE(actual, 0) << "case " << i;
    EXPECT_LE(actual, pred.cycles) << "case " << i;
    equal += actual == pred.cycles;
  }
  RecordProperty("reached", reached);
  RecordProperty("exact", equal);
  EXPECT_GT(reached, 120);
  EXPECT_GE(equal, reached * 97 / 100) << equal << " of " << reached << " exact";
}

TEST(Intercept, TheChaseKeepsTheRecoveryThreshold) {
  // A long chase started just above the threshold: the dashes stop short of it, so neither
  // effort nor recovery is lost, and he still gets there.
  Sim sim;
  sim.self.pos = Vec2(0, 0);
  sim.self.body = 0;
  sim.self.stamina = 2600;
  sim.ball.pos = Vec2(12, 0);
  sim.ball.vel = Vec2(0.4, 0);
  const double radius = sim.type.kickable_area(sim.sp) - physics::InterceptOptions{}.control_buffer;
  bool reached = false;
  for (int n = 0; n < 80 && !reached; ++n) {
    sim.step(intercept(sim.ctx()));
    ASSERT_GT(sim.self.stamina, sim.sp.recover_dec_thr * sim.sp.stamina_max) << "cycle " << n;
    reached = (sim.ball.pos - sim.self.pos).norm() <= radius;
  }
  EXPECT_TRUE(reached);
  EXPECT_DOUBLE_EQ(sim.self.recovery, 1.0);
  EXPECT_DOUBLE_EQ(sim.self.effort, sim.type.effort_max);
  // With plenty of stamina the first dash is a full one.
  Sim fresh;
  fresh.self.body = 0;
  fresh.ball.pos = Vec2(12, 0);
  const auto c = intercept(fresh.ctx());
  ASSERT_TRUE(c);
  EXPECT_EQ(c->text, rcss::cmd::dash(100).text);
}

TEST(Intercept, CountsTurnsAndDashes) {
  rcss::ServerParams sp;
  const auto t = rcss::default_player_type(sp);
  physics::PlayerState s;
  s.body = 90;  // side-on to a ball that rests 10 m ahead along +x
  const auto path = physics::ball_path(sp, {Vec2(10, 0), Vec2::Zero()}, 50);
  const auto r = physics::intercept(sp, t, s, path);
  EXPECT_EQ(r.turns, 1);
  EXPECT_EQ(r.cycles, r.turns + r.dashes);
  EXPECT_GT(r.dashes, 4);
  // The same ball 0.8 m away is already kickable.
  const auto near = physics::ball_path(sp, {Vec2(0.8, 0), Vec2::Zero()}, 50);
  EXPECT_EQ(physics::intercept(sp, t, s, near).cycles, 0);
}

TEST(InterceptTable, FindsTheFastestOfEachSide) {
  rcss::ServerParams sp;
  const auto t = rcss::default_player_type(sp);
  std::vector<physics::InterceptPlayer> players;
  auto add = [&](Vec2 pos, bool mate, bool self) {
    physics::InterceptPlayer p;
    p.state.pos = pos;
    p.type = &t;
    p.teammate = mate;
    p.self = self;
    players.push_back(p);
  };
  add(Vec2(-10, 0), true, true);
  add(Vec2(0, 5), true, false);
  add(Vec2(3, -2), false, false);
  add(Vec2(30, 0), false, false);
  physics::InterceptTable table;
  table.update(sp, {Vec2(0, 0), Vec2(1.5, 0)}, players);
  EXPECT_EQ(table.fastest_teammate(), 1);
  EXPECT_EQ(table.fastest_opponent(), 2);
  EXPECT_EQ(table.self_index(), 0);
  EXPECT_LT(table.opponent_cycles(), table.self_cycles());
  EXPECT_GT(table.results()[3].cycles, table.results()[2].cycles);
  // The fastest type of a list is the one with the highest top speed.
  std::vector<rcss::PlayerType> types(2, t);
  types[1].dash_power_rate = 0.0068;
  types[1].id = 1;
  EXPECT_EQ(physics::fastest_type(sp, types).id, 1);
}

// Racing only the opponents who may be the fastest gives the same fastest opponent, the same
// result for him and for every teammate as racing all 22, over random scenes with moving
// players, several player types, ties between clones and slow and fast balls.
TEST(InterceptTable, FastestOpponentOnlyMatchesTheFullRace) {
  rcss::ServerParams sp;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<rcss::PlayerType> types(6, rcss::default_player_type(sp));
  for (int i = 1; i < 6; ++i) {
    types[i].id = i;
    types[i].player_decay = 0.3 + 0.2 * u(rng);
    types[i].dash_power_rate = 0.005 + 0.002 * u(rng);
    types[i].kickable_margin = 0.6 + 0.2 * u(rng);
  }
  int skipped = 0, compared = 0;
  for (int scene = 0; scene < 400; ++scene) {
    std::vector<physics::InterceptPlayer> players;
    for (int i = 0; i < 22; ++i) {
      physics::InterceptPlayer p;
      p.state.pos = Vec2(-50 + 100 * u(rng), -32 + 64 * u(rng));
      p.state.vel = geom::polar(1.05 * u(rng), 360 * u(rng));  // up to full speed, any way
      p.state.body = -180 + 360 * u(rng);
      p.type = &types[static_cast<std::size_t>(i % 6)];
      p.teammate = i < 11;
      p.self = i == 3;
      players.push_back(p);
    }
    if (scene % 5 == 0) players[15] = players[14];  // a tie: the first in order wins
    const physics::BallState ball{Vec2(-40 + 80 * u(rng), -25 + 50 * u(rng)), geom::polar(3.0 * u(rng), 360 * u(rng))};
    physics::InterceptTable all, pruned;
    all.update(sp, ball, players);
    physics::InterceptOptions opt;
    opt.fastest_opponent_only = true;
    pruned.update(sp, ball, players, opt);
    ASSERT_EQ(pruned.fastest_opponent(), all.fastest_opponent()) << "scene " << scene;
    ASSERT_EQ(pruned.opponent_cycles(), all.opponent_cycles()) << "scene " << scene;
    ASSERT_EQ(pruned.fastest_teammate(), all.fastest_teammate());
    for (std::size_t i = 0; i < players.size(); ++i) {
      if (players[i].teammate) {
        ASSERT_EQ(pruned.results()[i].cycles, all.results()[i].cycles);
      } else if (pruned.results()[i].raced) {
        ASSERT_EQ(pruned.results()[i].cycles, all.results()[i].cycles);
        ++compared;
      } else {
        ++skipped;
        // A skipped opponent is never sooner than the fastest.
        ASSERT_TRUE(all.results()[i].cycles < 0 || all.results()[i].cycles >= all.opponent_cycles());
      }
    }
  }
  EXPECT_GT(skipped, 3 * 400);  // of 11 opponents a scene, about 5 need no race (1928 of 4400)
  EXPECT_GT(compared, 0);
}

}  // namespace
}  // namespace parallax::skills
