#include "rcss/parser.h"

#include <gtest/gtest.h>

#include "rcss/landmarks.h"

namespace parallax::rcss {
namespace {

template <typename T>
T parse_as(const std::string& text, Receiver r = Receiver::kPlayer) {
  const ParseResult res = parse_message(text, r);
  EXPECT_TRUE(res.ok()) << res.warning;
  if (!res.message || !std::holds_alternative<T>(*res.message)) {
    ADD_FAILURE() << "wrong kind for " << text;
    return T{};
  }
  return std::get<T>(*res.message);
}

TEST(Parser, Init) {
  auto m = parse_as<InitMsg>("(init r 7 before_kick_off)");
  EXPECT_EQ(m.side, Side::kRight);
  EXPECT_EQ(m.unum, 7);
  EXPECT_EQ(m.play_mode.kind, PlayModeKind::kBeforeKickOff);
  auto c = parse_as<CoachInitMsg>("(init l ok)", Receiver::kCoach);
  EXPECT_EQ(c.side, Side::kLeft);
  auto r = parse_as<ReconnectMsg>("(reconnect l play_on)");
  EXPECT_EQ(r.play_mode.kind, PlayModeKind::kPlayOn);
}

TEST(Parser, ServerParamKeepsTypedAndRawValues) {
  auto m = parse_as<ServerParamMsg>(
      "(server_param (ball_decay 0.9)(half_time 300)(synch_mode 1)(game_log_dir \"/x y\")"
      "(some_future_param 3))");
  EXPECT_DOUBLE_EQ(m.params.ball_decay, 0.9);
  EXPECT_EQ(m.params.half_time_cycles(), 3000);
  EXPECT_TRUE(m.params.synch_mode);
  EXPECT_EQ(m.params.raw.at("game_log_dir"), "/x y");
  EXPECT_EQ(m.params.raw.at("some_future_param"), "3");
}

TEST(Parser, OutOfRangeIntegerParameterIsAWarningNotUndefinedBehaviour) {
  // Found by the fuzzer: a huge value for an int parameter must not be cast.
  const ParseResult r = parse_message("(player_param (player_types 1e30))");
  EXPECT_FALSE(r.message.has_value());
  EXPECT_NE(r.warning.find("player_types"), std::string::npos);
  EXPECT_TRUE(parse_message("(player_param (player_types 18))").ok());
}

TEST(Parser, PlayerTypeV19Fields) {
  auto m = parse_as<PlayerTypeMsg>(
      "(player_type (id 3)(player_speed_max 1.05)(stamina_inc_max 43.2)(player_decay 0.35)"
      "(inertia_moment 3.7)(dash_power_rate 0.0061)(player_size 0.3)(kickable_margin 0.66)"
      "(kick_rand 0.06)(extra_stamina 60)(effort_max 0.96)(effort_min 0.56)"
      "(kick_power_rate 0.027)(foul_detect_probability 0.5)(catchable_area_l_stretch 1.1)"
      "(unum_far_length 20)(dist_noise_rate 0.0125)(land_focus_dist_noise_rate 0.00125))");
  EXPECT_EQ(m.type.id, 3);
  EXPECT_DOUBLE_EQ(m.type.player_decay, 0.35);
  EXPECT_DOUBLE_EQ(m.type.catchable_area_l_stretch, 1.1);
  ServerParams sp;
  EXPECT_NEAR(m.type.kickable_area(sp), 0.3 + 0.085 + 0.66, 1e-12);
}

TEST(Parser, GaussianSeeNoiseRates) {
  // v19 prints the rates in every player_type (HeteroPlayer::serializeParams) and, as server
  // params, in server_param; a v18 client gets neither and keeps rcssserver's defaults.
  auto t = parse_as<PlayerTypeMsg>(
      "(player_type (id 5)(player_decay 0.4)(dist_noise_rate 0.02)(focus_dist_noise_rate 0.03)"
      "(land_dist_noise_rate 0.004)(land_focus_dist_noise_rate 0.005))");
  EXPECT_DOUBLE_EQ(t.type.dist_noise_rate, 0.02);
  EXPECT_DOUBLE_EQ(t.type.focus_dist_noise_rate, 0.03);
  EXPECT_DOUBLE_EQ(t.type.land_dist_noise_rate, 0.004);
  EXPECT_DOUBLE_EQ(t.type.land_focus_dist_noise_rate, 0.005);
  const PlayerType d;
  EXPECT_DOUBLE_EQ(d.dist_noise_rate, 0.0125);
  EXPECT_DOUBLE_EQ(d.land_focus_dist_noise_rate, 0.00125);
  auto s = parse_as<ServerParamMsg>("(server_param (dist_noise_rate 0.025)(land_dist_noise_rate 0.0025))");
  EXPECT_DOUBLE_EQ(s.params.dist_noise_rate, 0.025);
  EXPECT_DOUBLE_EQ(s.params.focus_dist_noise_rate, 0.0125);
  // Type 0 is built from the server params, as HeteroPlayer::setDefaultGaussianObservationParams.
  const PlayerType t0 = default_player_type(s.params);
  EXPECT_DOUBLE_EQ(t0.dist_noise_rate, 0.025);
  EXPECT_DOUBLE_EQ(t0.land_dist_noise_rate, 0.0025);
  EXPECT_EQ(parse_as<OkMsg>("(ok gaussian_see)").text, "gaussian_see");
}

TEST(Parser, ChangePlayerTypeForms) {
  auto a = parse_as<ChangePlayerTypeMsg>("(change_player_type 2 12)");
  EXPECT_EQ(a.unum, 2);
  EXPECT_EQ(a.type, 12);
  auto b = parse_as<ChangePlayerTypeMsg>("(change_player_type 5)");
  EXPECT_FALSE(b.type.has_value());
  auto c = parse_as<ChangePlayerTypeMsg>("(change_player_type r 4 goalie)");
  EXPECT_TRUE(c.goalie);
  EXPECT_EQ(c.side, Side::kRight);
}

TEST(Parser, SenseBodyEveryField) {
  auto m = parse_as<SenseBodyMsg>(
      "(sense_body 10 (view_mode high narrow) (stamina 7616.61 0.993214 130183) (speed 0.42 -45) "
      "(head_angle 50) (kick 1) (dash 8) (turn 41) (say 2) (turn_neck 50) (catch 3) (move 4) "
      "(change_view 5) (change_focus 6) (arm (movable 1) (expires 2) (target 3.5 -4) (count 7)) "
      "(focus (target l 10) (count 11)) (tackle (expires 9) (count 12)) "
      "(collision (ball) (post)) (foul (charged 3) (card yellow)) (focus_point 10 -5))");
  EXPECT_EQ(m.time, 10);
  EXPECT_EQ(m.view_width, ViewWidth::kNarrow);
  EXPECT_DOUBLE_EQ(m.stamina, 7616.61);
  EXPECT_DOUBLE_EQ(m.capacity, 130183);
  EXPECT_DOUBLE_EQ(m.speed_dir, -45);
  EXPECT_EQ(m.kick_count, 1);
  EXPECT_EQ(m.catch_count, 3);
  EXPECT_EQ(m.change_focus_count, 6);
  EXPECT_EQ(m.arm.movable, 1);
  EXPECT_DOUBLE_EQ(m.arm.target_dist, 3.5);
  EXPECT_EQ(m.arm.count, 7);
  EXPECT_EQ(m.focus.side, Side::kLeft);
  EXPECT_EQ(m.focus.unum, 10);
  EXPECT_EQ(m.tackle.expires, 9);
  EXPECT_TRUE(m.collision.ball);
  EXPECT_FALSE(m.collision.player);
  EXPECT_TRUE(m.collision.post);
  EXPECT_EQ(m.foul.charged, 3);
  EXPECT_EQ(m.foul.card, SenseBodyMsg::Foul::Card::kYellow);
  EXPECT_DOUBLE_EQ(m.focus_point_dir, -5);
}

TEST(Parser, SeeObjectsWithEveryOptionalField) {
  auto m = parse_as<SeeMsg>(
      "(see 42 ((f c) 10.3 -1 -0 0.1) ((f p r b) 70.8 54) ((g r) 69.4 32) ((F) 2.1 150) ((G) 1 1) "
      "((b) 24.5 11 0.49 1e-05) ((p \"Opp\" 7 goalie) 10 0 0 0 12 -30 45 k) "
      "((p \"Opp\" 3) 5 1 -0.2 0.4 5 6 t) ((p \"Us\") 33.1 -88) ((p \"Us\") 30 -8 17) ((p) 50 2) "
      "((P) 1.5 170) ((B) 0.9 -120) ((l r) 77.5 90))");
  EXPECT_EQ(m.time, 42);
  ASSERT_EQ(m.landmarks.size(), 5u);
  EXPECT_EQ(landmark(*m.landmarks[0].index).name, "f c");
  EXPECT_EQ(*m.landmarks[0].rel.dist_chg, 0.0);
  EXPECT_DOUBLE_EQ(*m.landmarks[0].rel.dir_chg, 0.1);
  EXPECT_FALSE(m.landmarks[1].rel.dist_chg.has_value());
  EXPECT_TRUE(m.landmarks[2].goal);
  EXPECT_FALSE(m.landmarks[3].index.has_value());
  EXPECT_TRUE(m.landmarks[4].goal);
  ASSERT_TRUE(m.ball.has_value());  // the later (B) replaces (b): only one ball per see
  EXPECT_TRUE(m.ball->close);
  ASSERT_EQ(m.players.size(), 6u);
  EXPECT_TRUE(m.players[0].goalie);
  EXPECT_EQ(*m.players[0].point_dir, 45);
  EXPECT_TRUE(m.players[0].kicking);
  EXPECT_EQ(*m.players[0].body_dir, 12);
  EXPECT_EQ(*m.players[0].head_dir, -30);
  EXPECT_TRUE(m.players[1].tackling);
  EXPECT_DOUBLE_EQ(*m.players[1].rel.dist_chg, -0.2);
  EXPECT_FALSE(m.players[2].unum.has_value());
  EXPECT_EQ(*m.players[3].point_dir, 17);
  EXPECT_FALSE(m.players[3].rel.dist_chg.has_value());
  EXPECT_FALSE(m.players[4].team.has_value());
  EXPECT_TRUE(m.players[5].close);
  ASSERT_EQ(m.lines.size(), 1u);
  EXPECT_EQ(m.lines[0].which, 'r');
}

TEST(Parser, HearEveryForm) {
  auto ref = parse_as<HearMsg>("(hear 0 referee kick_off_l)");
  EXPECT_EQ(ref.sender, HearSender::kReferee);
  EXPECT_EQ(ref.text, "kick_off_l");
  auto self = parse_as<HearMsg>("(hear 2 self \"Peq2s9\")");
  EXPECT_EQ(self.sender, HearSender::kSelf);
  auto our = parse_as<HearMsg>("(hear 3 75 our 3 \"Ryz)/rV?bu\")");
  EXPECT_EQ(our.sender, HearSender::kOurPlayer);
  EXPECT_EQ(*our.unum, 3);
  EXPECT_EQ(*our.dir, 75);
  EXPECT_EQ(our.text, "Ryz)/rV?bu");
  auto opp = parse_as<HearMsg>("(hear 3 -168 opp \"x\")");
  EXPECT_EQ(opp.sender, HearSender::kOpponent);
  auto partial = parse_as<HearMsg>("(hear 3 our 4)");
  EXPECT_TRUE(partial.partial);
  auto partial_opp = parse_as<HearMsg>("(hear 3 opp)");
  EXPECT_TRUE(partial_opp.partial);
  auto coach = parse_as<HearMsg>("(hear 5 coach \"go\")");
  EXPECT_EQ(coach.sender, HearSender::kCoach);
  auto ol = parse_as<HearMsg>("(hear 5 online_coach_right (freeform \"hi\"))");
  EXPECT_EQ(ol.sender, HearSender::kOnlineCoachRight);
  EXPECT_EQ(ol.text, "(freeform \"hi\")");
  auto heard = parse_as<HearMsg>("(hear 1 (p \"HeliosA\" 2) \"Peq2s9\")", Receiver::kCoach);
  EXPECT_EQ(heard.sender, HearSender::kPlayer);
  EXPECT_EQ(*heard.team, "HeliosA");
  EXPECT_EQ(*heard.unum, 2);
}

TEST(Parser, FullState) {
  auto m = parse_as<FullStateMsg>(
      "(fullstate 12 (pmode play_on) (vmode high normal) (count 0 1 2 3 4 5 6 7 8) "
      "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 1 2) ((b) 1.5 -2 0.3 0.1) "
      "((p l 1 g 0) -50 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)) "
      "((p r 9 4) 10 5 0.1 0.2 -90 30 3.2 45 (focus_point 0 0) (stamina 7000 0.9 1 120000) k y))");
  EXPECT_EQ(m.time, 12);
  EXPECT_EQ(m.play_mode.kind, PlayModeKind::kPlayOn);
  EXPECT_EQ(m.their_score, 2);
  EXPECT_DOUBLE_EQ(m.ball_x, 1.5);
  ASSERT_EQ(m.players.size(), 2u);
  EXPECT_TRUE(m.players[0].goalie);
  EXPECT_EQ(m.players[1].type, 4);
  EXPECT_DOUBLE_EQ(*m.players[1].point_dir, 45);
  EXPECT_DOUBLE_EQ(m.players[1].stamina, 7000);
}

TEST(Parser, SmallMessages) {
  EXPECT_EQ(parse_as<OkMsg>("(ok synch_see)").text, "synch_see");
  EXPECT_EQ(parse_as<ErrorMsg>("(error unknown_command)").text, "unknown_command");
  EXPECT_EQ(parse_as<WarningMsg>("(warning message_not_null_terminated)").text,
            "message_not_null_terminated");
  auto s = parse_as<ScoreMsg>("(score 100 2 1)");
  EXPECT_EQ(s.ours, 2);
  parse_as<ThinkMsg>("(think)");
  parse_as<ClangMsg>("(clang (ver (p \"HeliosA\" 1 goalie) 7 8))", Receiver::kCoach);
  auto g = parse_as<SeeGlobalMsg>(
      "(see_global 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) "
      "((p \"HeliosA\" 1 goalie) -49 0 0 0 -6 0) ((p \"B\" 2) -6 -37 0.1 0 90 10 30 k y))",
      Receiver::kCoach);
  ASSERT_EQ(g.players.size(), 2u);
  // Denormals the server prints (seen live) are numbers, not errors; overflow is rejected.
  auto tiny = parse_as<SeeGlobalMsg>(
      "(see_global 484 ((b) -19.9 11.6 1.0457e-308 -1e-320))", Receiver::kCoach);
  EXPECT_NEAR(tiny.ball_vx, 0.0, 1e-300);
  EXPECT_FALSE(parse_message("(see 1 ((b) 1e999 1))").message.has_value());
  EXPECT_TRUE(g.players[0].goalie);
  EXPECT_TRUE(g.players[1].kicking);
  EXPECT_EQ(*g.players[1].point_dir, 30);
  EXPECT_TRUE(g.players[1].yellow_card);
}

// Malformed input ends in a warning and no message, never in a crash.
class MalformedInput : public ::testing::TestWithParam<std::string> {};

TEST_P(MalformedInput, YieldsWarningAndNoMessage) {
  const ParseResult r = parse_message(GetParam());
  EXPECT_FALSE(r.message.has_value());
  EXPECT_FALSE(r.warning.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedInput,
    ::testing::Values(
        "", "   ", "sense_body 1", "(sense_body 1 (view_mode high normal)",  // truncated
        "(see 1 ((f c) 10 2)))",                                             // extra ')'
        "(see 1 ((f c) 10 2) ((b) 3", "(sense_body x (view_mode high normal))",  // wrong type
        "(sense_body 1 (view_mode high huge))", "(see 1 ((f z z) 10 2))", "(see 1 ((b) nan 1))",
        "(see 1 ((b) 1))", "(see 1 ((p \"A\" 99) 1 2))", "(init l x play_on)",
        "(init q 1 play_on)", "(init l 1 no_such_mode)", "(hear 1 12 their \"x\")",
        "(hear 1 referee)", "(unknown_message 1 2 3)", "(score 1 2)", "(think extra)",
        "(server_param (ball_decay fast))", "(player_type (player_decay 0.4))",
        "(see 1 ((p \"unterminated) 1 2))", std::string("(see 1 \x01\x02\xff)"),
        std::string("(hear 1 self a\0b)", 17), std::string(65537, '('),
        std::string(200, '(') + std::string(200, ')'), "((((((((((((((((((((x))))))))))))))))))))"));

TEST(Parser, BinaryGarbageNeverCrashes) {
  std::uint32_t state = 12345;
  for (int i = 0; i < 2000; ++i) {
    std::string s = "(";
    const int len = 1 + static_cast<int>(state % 300);
    for (int k = 0; k < len; ++k) {
      state = state * 1664525u + 1013904223u;
      s += static_cast<char>(state >> 24);
    }
    const ParseResult r = parse_message(s);
    EXPECT_TRUE(r.message.has_value() || !r.warning.empty());
  }
}

TEST(Parser, SixtyFourKilobyteDatagramIsRejectedWithWarning) {
  std::string big = "(see 1";
  while (big.size() < 64 * 1024 + 10) big += " ((b) 1 2)";
  big += ")";
  const ParseResult r = parse_message(big);
  EXPECT_FALSE(r.message.has_value());
  EXPECT_NE(r.warning.find("longer"), std::string::npos);
}

}  // namespace
}  // namespace parallax::rcss
