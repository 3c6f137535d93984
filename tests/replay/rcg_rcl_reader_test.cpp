// The rcg and rcl readers on literal lines and on a recorded match.
#include <gtest/gtest.h>

#include "replay/rcg_reader.h"
#include "replay/rcl_reader.h"
#include "support/shared_data.h"

namespace parallax::replay {
namespace {

TEST(RcgReader, ParsesAShowLine) {
  const std::string line =
      "(show 3 ((b) 1.5 -2 0.1 -0.2) ((l 1) 0 0x9 -49.4093 -0.1564 -0.0255 -0.0182 107.19 -48 "
      "(v h 120) (fp 0 0) (s 8000 1 1 130527) (f l 3) (c 0 2 51 0 1 54 2 1 0 0 3 0)) "
      "((r 2) 12 0x1001 23 4 0 0 13.6 -80 10 20 (v l 60) (fp 5 10) (s 7892.58 0.99 0.9 130507) "
      "(c 1 2 40 0 1 43 2 1 1 0 3 7)))";
  RcgShow s;
  ASSERT_TRUE(parse_show_line(line, s));
  EXPECT_EQ(s.time, 3);
  EXPECT_EQ(s.ball.pos, Vec2(1.5, -2));
  const RcgPlayer& g = s.players[RcgShow::index('l', 1)];
  EXPECT_TRUE(g.has(state_bit::kGoalie));
  EXPECT_DOUBLE_EQ(g.body, 107.19);
  EXPECT_EQ(g.focus_side, 'l');
  EXPECT_EQ(g.counters[kCountTurn], 51);
  EXPECT_DOUBLE_EQ(g.capacity, 130527);
  const RcgPlayer& r2 = s.players[RcgShow::index('r', 2)];
  EXPECT_EQ(r2.type, 12);
  EXPECT_TRUE(r2.has(state_bit::kTackle));
  EXPECT_TRUE(r2.pointing);
  EXPECT_EQ(r2.point, Vec2(10, 20));
  EXPECT_FALSE(r2.view_high);
  EXPECT_DOUBLE_EQ(r2.focus_dist, 5);
  EXPECT_EQ(r2.counters[kCountChangeFocus], 7);
  EXPECT_FALSE(s.players[RcgShow::index('r', 5)].enabled());
  EXPECT_FALSE(parse_show_line("(show 3 ((b) 1 2 3)", s));
}

TEST(RclReader, ParsesCommandsAndSources) {
  auto e = parse_rcl_line("37,20\tRecv HeliosB_11: (dash 45.878)(turn_neck -80)(say \"a)(b\")(done)");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->time, 37);
  EXPECT_EQ(e->stoppage, 20);
  EXPECT_EQ(e->team, "HeliosB");
  EXPECT_EQ(e->unum, 11);
  ASSERT_EQ(e->commands.size(), 4u);
  EXPECT_EQ(e->commands[0].head(), "dash");
  EXPECT_DOUBLE_EQ(*command_number(e->commands[0], 0), 45.878);
  EXPECT_EQ(e->commands[2].head(), "say");
  auto legs = parse_rcl_line("5,0\tRecv My_Team_3: (dash (l 50 10) (r 60 -10))");
  ASSERT_TRUE(legs);
  EXPECT_EQ(legs->team, "My_Team");
  ASSERT_EQ(legs->commands.size(), 1u);
  EXPECT_TRUE(legs->commands[0].items[1].is_list());
  auto coach = parse_rcl_line("5892,0\tRecv HeliosB_Coach: (change_player_type 8 5)");
  ASSERT_TRUE(coach);
  EXPECT_EQ(coach->source, RclEntry::Source::kCoach);
  auto ref = parse_rcl_line("5891,0\t(referee goal_kick_l)");
  ASSERT_TRUE(ref);
  EXPECT_EQ(ref->source, RclEntry::Source::kReferee);
  EXPECT_FALSE(parse_rcl_line("garbage"));
  // A malformed command stops the parse, as in the server.
  EXPECT_EQ(split_commands("(turn 10)(dash 10").size(), 1u);
}

TEST(RcgReader, ReadsARecordedMatch) {
  const auto dir = test::shared_data_dir() / "match-04";
  if (!std::filesystem::exists(dir / "match.rcg.gz")) GTEST_SKIP() << "no recorded match";
  const auto log = read_rcg((dir / "match.rcg.gz").string());
  ASSERT_TRUE(log);
  EXPECT_EQ(log->version, 6);
  EXPECT_EQ(log->types.size(), 18u);
  EXPECT_EQ(log->team_left, "HeliosA");
  EXPECT_GT(log->shows.size(), 6000u);
  EXPECT_DOUBLE_EQ(log->server.ball_decay, 0.94);
  // Stoppages: several shows share a time, numbered from 0.
  int max_stoppage = 0;
  for (const auto& s : log->shows) max_stoppage = std::max(max_stoppage, s.stoppage_index);
  EXPECT_GT(max_stoppage, 10);
  int connected = 0;
  for (const auto& p : log->shows.back().players) connected += p.enabled();
  EXPECT_EQ(connected, 22);
}

}  // namespace
}  // namespace parallax::replay
