#include "coach/type_choice.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "coach/coach_decision.h"
#include "coach/stamina_watch.h"
#include "physics/player_model.h"
#include "rcss/parser.h"

namespace parallax::coach {
namespace {

using rcss::PlayerType;

// 18 types drawn as rcssserver's heteroplayer.cpp draws them (type 0 the defaults).
std::vector<PlayerType> hetero_types(const rcss::ServerParams& sp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<PlayerType> out{rcss::default_player_type(sp)};
  while (out.size() < 18) {
    PlayerType t = rcss::default_player_type(sp);
    t.id = static_cast<int>(out.size());
    const double d1 = -0.3 + 0.6 * u(rng);  // speed trade-off
    t.player_decay = 0.4 + 0.2 * (d1 + 0.3) / 0.6 * 0.5;
    t.inertia_moment = 5.0 + 25.0 * (t.player_decay - 0.4);
    const double d2 = u(rng);
    t.dash_power_rate = 0.006 - 0.002 * d2 * 0.5;
    t.stamina_inc_max = 45.0 - 30.0 * d2 * 0.5;
    const double d3 = -0.1 + 0.2 * u(rng);
    t.kickable_margin = 0.7 + d3;
    t.kick_rand = 0.1 + d3;
    const double d4 = 50.0 * u(rng);
    t.extra_stamina = 50.0 + d4;
    t.effort_max = 1.0 - 0.004 * d4;
    t.effort_min = 0.6 - 0.004 * d4;
    const double speed = 100.0 * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
    if (speed < 0.75 || speed > 1.05) continue;
    out.push_back(t);
  }
  return out;
}

TEST(TypeChoice, RatingsFollowThePhysics) {
  const rcss::ServerParams sp;
  const PlayerType def = rcss::default_player_type(sp);
  const TypeRating r = rate_type(sp, def);
  EXPECT_NEAR(r.speed, 1.0, 1e-9);  // 100 * 0.006 / 0.6
  EXPECT_NEAR(r.kickable, 0.3 + 0.085 + 0.7, 1e-9);
  // From rest at full power: 0.6, then 0.84, 0.936 ... 0.95 is passed in the 4th step.
  EXPECT_EQ(r.accel_cycles, 4);
  // Holding 1.0 m/cycle costs 100 stamina a cycle against 45 recovered.
  EXPECT_NEAR(r.drain, 55.0, 1e-9);
  PlayerType slow = def;
  slow.dash_power_rate = 0.005;
  EXPECT_LT(rate_type(sp, slow).speed, r.speed);
}

TEST(TypeChoice, InitialTypesAreDistinctWithinLimitsAndFastestAtTheBack) {
  const rcss::ServerParams sp;
  const auto formations = tactics::FormationSet::builtin();
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto types = hetero_types(sp, seed);
    TypeLimits limits;
    limits.on_field.fill(-1);
    const auto changes = initial_types(sp, types, formations, 1, limits);
    ASSERT_EQ(changes.size(), 11u);
    std::set<int> used;
    for (const auto& c : changes) {
      EXPECT_TRUE(limits.allows(c.unum, c.type)) << "player " << c.unum << " type " << c.type;
      limits.apply(c);
      EXPECT_TRUE(used.insert(c.type).second) << "type " << c.type << " twice (pt_max 1)";
      if (c.unum == 1) EXPECT_EQ(c.type, 0);
      else EXPECT_NE(c.type, 0) << "type 0 twice";
    }
    // The central defenders choose first: no type left for a later role is faster than both.
    std::vector<TypeRating> all;
    for (const auto& t : types) all.push_back(rate_type(sp, t));
    double cb_score = 0.0, best_left = -1.0;
    for (const auto& c : changes)
      if (c.unum == 2) cb_score = type_score(RoleNeed::kCentralDefender, all[static_cast<std::size_t>(c.type)], all);
    for (const auto& r : all)
      if (!used.count(r.id)) best_left = std::max(best_left, type_score(RoleNeed::kCentralDefender, r, all));
    EXPECT_GE(cb_score, best_left);
  }
}

TEST(TypeChoice, SubstitutionsRespectTheServersLimits) {
  const rcss::ServerParams sp;
  const auto formations = tactics::FormationSet::builtin();
  const auto types = hetero_types(sp, 3);
  TypeLimits l;
  for (int u = 1; u <= 11; ++u) l.on_field[static_cast<std::size_t>(u)] = u - 1;  // types 0..10 on the field
  l.after_kick_off = true;
  l.used.assign(18, 0);
  for (int t = 0; t <= 10; ++t) l.used[static_cast<std::size_t>(t)] = 1;
  l.subs_left = 3;
  EXPECT_FALSE(l.allows(5, 3)) << "type 3 is on the field";
  EXPECT_FALSE(l.allows(5, 0)) << "type 0 is used";
  EXPECT_TRUE(l.allows(5, 11));
  for (int i = 0; i < 3; ++i) {
    const auto c = substitute(sp, types, formations, 4 + i, l);
    ASSERT_TRUE(c.has_value());
    EXPECT_GE(c->type, 11) << "a type used since the kick-off is not given again";
    l.apply(*c);
  }
  EXPECT_EQ(l.subs_left, 0);
  EXPECT_FALSE(substitute(sp, types, formations, 9, l).has_value()) << "subs_max reached";
  // A type given up in a substitution is used: it cannot come back.
  l.subs_left = 1;
  l.on_field[4] = 11;
  EXPECT_FALSE(l.allows(6, 3));
}

TEST(StaminaWatch, TracksASimulatedRunner) {
  const rcss::ServerParams sp;
  const PlayerType type = rcss::default_player_type(sp);
  physics::PlayerState truth;
  StaminaWatch watch;
  for (int t = 1; t <= 600; ++t) {
    physics::PlayerCommand cmd;
    // Runs hard for 40 cycles, walks for 20, now and then backwards-sideways.
    if (t % 60 < 40) cmd = {physics::BodyAction::kDash, 100.0, t % 120 < 60 ? 0.0 : 90.0, 0.0, {}};
    else if (t % 60 < 50) cmd = {physics::BodyAction::kDash, 30.0, 0.0, 0.0, {}};
    truth = physics::step_player(sp, type, truth, cmd);
    watch.observe(sp, t, SeenMate{7, truth.vel, truth.body}, type);
  }
  const auto& est = watch.estimate(7);
  EXPECT_NEAR(est.stamina, truth.stamina, 0.05 * sp.stamina_max);
  EXPECT_NEAR(est.capacity, truth.capacity, 0.02 * sp.stamina_capacity);
  EXPECT_LT(truth.capacity, sp.stamina_capacity - 10000.0) << "the run must have cost capacity";
  watch.recover_all(sp, type, 7);
  EXPECT_DOUBLE_EQ(watch.estimate(7).stamina, sp.stamina_max);
}

}  // namespace
}  // namespace parallax::coach

namespace parallax::coach {
namespace {

rcss::Message parse_msg(const std::string& s) {
  auto r = rcss::parse_message(s, rcss::Receiver::kCoach);
  EXPECT_TRUE(r.message.has_value()) << s << ": " << r.warning;
  return *r.message;
}

// A see_global with our 11 players, player 7 running at `speed7` along +x.
std::string see_global(int t, double x7, double speed7) {
  std::string s = "(see_global " + std::to_string(t) + " ((g l) -52.5 0) ((g r) 52.5 0) ((b) 0 0 0 0)";
  for (int u = 1; u <= 11; ++u) {
    const double x = u == 7 ? x7 : -40.0 + 3.0 * u, vx = u == 7 ? speed7 : 0.0;
    char buf[160];
    std::snprintf(buf, sizeof buf, " ((p \"Parallax\" %d%s) %.4f %.4f %.4f 0 0 0)", u, u == 1 ? " goalie" : "", x,
                  -20.0 + 3.0 * u, vx);
    s += buf;
  }
  return s + ")";
}

TEST(CoachDecision, AssignsTypesOnceBeforeKickOffAndSubstitutesATiredPlayer) {
  CoachDecision coach(tactics::FormationSet::builtin());
  world::GameState game("Parallax");
  auto feed = [&](const std::string& text) {
    const auto m = parse_msg(text);
    game.on_message(m);
    return coach.on_message(m, game);
  };
  feed("(init l ok)");
  feed("(server_param (half_time 30) (simulator_step 100) (stamina_capacity 10000))");
  feed("(player_param (player_types 18) (subs_max 3) (pt_max 1) (allow_mult_default_type 0))");
  const rcss::ServerParams sp;
  for (const auto& t : hetero_types(sp, 5)) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "(player_type (id %d) (player_speed_max %.4f) (stamina_inc_max %.4f) (player_decay %.4f) "
                  "(inertia_moment %.4f) (dash_power_rate %.6f) (player_size 0.3) (kickable_margin %.4f) "
                  "(kick_rand %.4f) (extra_stamina %.4f) (effort_max %.4f) (effort_min %.4f))",
                  t.id, t.player_speed_max, t.stamina_inc_max, t.player_decay, t.inertia_moment, t.dash_power_rate,
                  t.kickable_margin, t.kick_rand, t.extra_stamina, t.effort_max, t.effort_min);
    EXPECT_TRUE(feed(buf).empty());
  }
  const auto first = feed(see_global(0, 0.0, 0.0));
  ASSERT_EQ(first.size(), 11u);
  EXPECT_EQ(first.front().text, "(change_player_type 1 0)");
  EXPECT_TRUE(feed(see_global(0, 0.0, 0.0)).empty()) << "only once";
  for (const auto& c : first) feed("(" + c.text.substr(1, c.text.size() - 2).replace(0, 18, "change_player_type") + ")");
  // Player 7 runs flat out from the kick-off; the others stand. In the second half, at a
  // stoppage, he is the one substituted (his capacity cannot last), and only he.
  feed("(hear 0 referee kick_off_l)");
  feed(see_global(0, 0.0, 0.0));
  feed("(hear 0 referee play_on)");
  double x = 0.0;
  std::vector<rcss::Command> subs;
  for (int t = 1; t < 599; ++t) {
    const double v = (t / 40) % 2 == 0 ? 0.6 : 0.0;  // runs, stops, runs...
    x += v;
    if (x > 40.0) x = -40.0;
    if (t == 480) feed("(hear 480 referee kick_in_r)");
    if (t == 490) feed("(hear 490 referee play_on)");
    const auto out = feed(see_global(t, x, v));
    subs.insert(subs.end(), out.begin(), out.end());
  }
  ASSERT_EQ(subs.size(), 1u) << "one tired player, substituted once; mode " << rcss::to_string(game.play_mode())
                             << " half " << game.server().half_time_cycles() << " capacity "
                             << coach.watch().estimate(7).capacity << " recovery " << coach.watch().estimate(7).recovery;
  EXPECT_EQ(subs.front().text.rfind("(change_player_type 7 ", 0), 0u) << subs.front().text;
}

}  // namespace
}  // namespace parallax::coach
