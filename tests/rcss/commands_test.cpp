#include "rcss/commands.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rcss/sexp.h"

namespace parallax::rcss {
namespace {

// Parses a built command back and returns its S-expression, failing the test when it is not one
// clean list.
SExp reparse(const Command& c) {
  const SExpResult r = read_sexp(c.text);
  EXPECT_TRUE(r.value.has_value()) << c.text << ": " << r.error;
  return r.value.value_or(SExp{});
}

double num_at(const SExp& e, std::size_t i) { return e.items.at(i).number().value_or(-9999); }

TEST(FormatNumber, PrintsWhatTheServerLexerAccepts) {
  EXPECT_EQ(format_number(10.0), "10");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(-0.00001), "0");
  EXPECT_EQ(format_number(1e-5, 6), "0.00001");
  EXPECT_EQ(format_number(12.5), "12.5");
  EXPECT_EQ(format_number(-3.14159265), "-3.1416");
  EXPECT_EQ(format_number(std::nan("")), "0");
  EXPECT_EQ(format_number(1.0 / 0.0), "0");
}

TEST(Commands, BodyCommandsRoundTrip) {
  auto d = reparse(cmd::dash(80.5, -45));
  EXPECT_EQ(d.head(), "dash");
  EXPECT_DOUBLE_EQ(num_at(d, 1), 80.5);
  EXPECT_DOUBLE_EQ(num_at(d, 2), -45);
  EXPECT_EQ(reparse(cmd::dash(100)).items.size(), 2u);
  auto legs = reparse(cmd::dash_legs(cmd::LegDash{50, 10}, cmd::LegDash{60, -10}));
  ASSERT_EQ(legs.items.size(), 3u);
  EXPECT_EQ(legs.items[1].head(), "l");
  EXPECT_DOUBLE_EQ(num_at(legs.items[2], 1), 60);
  EXPECT_DOUBLE_EQ(num_at(reparse(cmd::turn(-30.25)), 1), -30.25);
  auto k = reparse(cmd::kick(100, 12.3456));
  EXPECT_DOUBLE_EQ(num_at(k, 2), 12.3456);
  EXPECT_DOUBLE_EQ(num_at(reparse(cmd::tackle(-90)), 1), -90);
  EXPECT_EQ(reparse(cmd::tackle(30, true)).items.at(2).text, "on");
  EXPECT_EQ(reparse(cmd::tackle(30, false)).items.at(2).text, "off");
  EXPECT_DOUBLE_EQ(num_at(reparse(cmd::catch_ball(45)), 1), 45);
  auto mv = reparse(cmd::move(-10.5, 3));
  EXPECT_DOUBLE_EQ(num_at(mv, 1), -10.5);
  EXPECT_DOUBLE_EQ(num_at(mv, 2), 3);
  for (const Command& c : {cmd::dash(1), cmd::turn(1), cmd::kick(1, 1), cmd::tackle(1),
                           cmd::catch_ball(1), cmd::move(1, 1)})
    EXPECT_TRUE(c.is_body()) << c.text;
  for (const Command& c : {cmd::turn_neck(1), cmd::change_view(ViewWidth::kWide), cmd::done()})
    EXPECT_FALSE(c.is_body()) << c.text;
}

TEST(Commands, OtherPlayerCommandsRoundTrip) {
  EXPECT_DOUBLE_EQ(num_at(reparse(cmd::turn_neck(-90)), 1), -90);
  auto say = cmd::say("ab(1)+x");
  ASSERT_TRUE(say.has_value());
  auto s = reparse(*say);
  EXPECT_TRUE(s.items.at(1).is_string());
  EXPECT_EQ(s.items.at(1).text, "ab(1)+x");
  EXPECT_FALSE(cmd::say("waytoolongmessage").has_value());
  EXPECT_FALSE(cmd::say("bad\"q").has_value());
  EXPECT_FALSE(cmd::say("").has_value());
  auto p = reparse(cmd::pointto(12.5, -30));
  EXPECT_DOUBLE_EQ(num_at(p, 1), 12.5);
  EXPECT_EQ(reparse(cmd::pointto_off()).items.at(1).text, "off");
  auto a = reparse(cmd::attentionto(cmd::AttentionTeam::kOpp, 9));
  EXPECT_EQ(a.items.at(1).text, "opp");
  EXPECT_DOUBLE_EQ(num_at(a, 2), 9);
  EXPECT_EQ(reparse(cmd::attentionto_off()).items.at(1).text, "off");
  EXPECT_EQ(reparse(cmd::change_view(ViewWidth::kNarrow)).items.at(1).text, "narrow");
  EXPECT_EQ(reparse(cmd::change_view(ViewWidth::kWide, ViewQuality::kLow)).items.at(2).text,
            "low");
  auto f = reparse(cmd::change_focus(10, -5.5));
  EXPECT_DOUBLE_EQ(num_at(f, 2), -5.5);
  auto e = reparse(cmd::ear(true, cmd::EarTeam::kOpp, cmd::EarMode::kPartial));
  EXPECT_EQ(to_string(e), "(ear (on opp partial))");
  EXPECT_EQ(to_string(reparse(cmd::ear(false))), "(ear (off))");
  EXPECT_EQ(reparse(cmd::synch_see()).head(), "synch_see");
  EXPECT_EQ(cmd::gaussian_see().text, "(gaussian_see)");
  EXPECT_EQ(cmd::gaussian_see().kind, CommandKind::kGaussianSee);
  EXPECT_FALSE(cmd::gaussian_see().is_body());
  EXPECT_EQ(reparse(cmd::done()).head(), "done");
  EXPECT_EQ(reparse(cmd::bye()).head(), "bye");
  EXPECT_EQ(reparse(cmd::score()).head(), "score");
  EXPECT_EQ(reparse(cmd::sense_body()).head(), "sense_body");
  EXPECT_EQ(to_string(reparse(cmd::init_player("Parallax", 18, true))),
            "(init Parallax (version 18) (goalie))");
  EXPECT_EQ(to_string(reparse(cmd::init_player("Par allax!", 19, false))),
            "(init Parallax (version 19))");
  EXPECT_EQ(to_string(reparse(cmd::reconnect("Parallax", 4))), "(reconnect Parallax 4)");
}

TEST(Commands, CoachCommandsRoundTrip) {
  EXPECT_EQ(to_string(reparse(cmd::init_coach("Parallax", 18))), "(init Parallax (version 18))");
  EXPECT_EQ(to_string(reparse(cmd::coach_change_player_type(3, 11))),
            "(change_player_type 3 11)");
  auto say = reparse(cmd::coach_say_freeform("go \"left\""));
  EXPECT_EQ(to_string(say), "(say (freeform \"go left\"))");
  EXPECT_EQ(to_string(reparse(cmd::eye(true))), "(eye on)");
  EXPECT_EQ(to_string(reparse(cmd::look())), "(look)");
}

TEST(Commands, JoinPutsSayLast) {
  const std::string s =
      join_commands({*cmd::say("hi"), cmd::dash(100, 0), cmd::turn_neck(30), cmd::done()});
  EXPECT_EQ(s, "(dash 100 0)(turn_neck 30)(done)(say \"hi\")");
}

}  // namespace
}  // namespace parallax::rcss
