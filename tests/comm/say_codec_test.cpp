// The say codec: round trips at the documented resolution over the whole pitch, the server's
// length and alphabet, foreign or malformed text refused.
#include "comm/say_codec.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace parallax::comm {
namespace {

bool server_accepts(const std::string& s) {
  if (s.size() > 10) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && !std::strchr("().+-*/?<>_ ", c)) return false;
  return true;
}

TEST(SayCodec, BallRoundTripsWithinHalfAStepEverywhere) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-54, 54), y(-35, 35), v(-3, 3);
  std::uniform_int_distribution<int> cls(0, 3), unum(1, 11), kind(0, 2);
  for (int i = 0; i < 5000; ++i) {
    BallReport b;
    b.pos = {x(rng), y(rng)};
    b.vel = {v(rng), v(rng)};
    b.sigma_class = cls(rng);
    const int k = kind(rng);
    if (k == 1) b.player = HeardPlayer{unum(rng) % 2 == 0, unum(rng), {x(rng), y(rng)}};
    if (k == 2) b.pass_receiver = unum(rng);
    const auto text = encode(b);
    ASSERT_TRUE(text);
    EXPECT_EQ(text->size(), 10u);
    EXPECT_TRUE(server_accepts(*text)) << *text;
    const auto m = decode(*text);
    ASSERT_TRUE(m && m->ball && !m->players) << *text;
    EXPECT_NEAR(m->ball->pos.x(), b.pos.x(), kBallStep / 2 + 1e-9);
    EXPECT_NEAR(m->ball->pos.y(), b.pos.y(), kBallStep / 2 + 1e-9);
    EXPECT_NEAR(m->ball->vel.x(), b.vel.x(), kVelStep / 2 + 1e-9);
    EXPECT_NEAR(m->ball->vel.y(), b.vel.y(), kVelStep / 2 + 1e-9);
    EXPECT_EQ(m->ball->sigma_class, b.sigma_class);
    EXPECT_EQ(m->ball->pass_receiver, b.pass_receiver);
    ASSERT_EQ(m->ball->player.has_value(), b.player.has_value());
    if (b.player) {
      EXPECT_EQ(m->ball->player->teammate, b.player->teammate);
      EXPECT_EQ(m->ball->player->unum, b.player->unum);
      EXPECT_NEAR(m->ball->player->pos.x(), b.player->pos.x(), kPlayerStep / 2 + 1e-9);
      EXPECT_NEAR(m->ball->player->pos.y(), b.player->pos.y(), kPlayerStep / 2 + 1e-9);
    }
  }
}

TEST(SayCodec, PlayersRoundTrip) {
  PlayersReport r;
  r.players = {{true, 11, {-54, -35}}, {false, 1, {54, 35}}, {false, 11, {3.33, -7.71}}};
  const auto text = encode(r);
  ASSERT_TRUE(text);
  EXPECT_TRUE(server_accepts(*text));
  const auto m = decode(*text);
  ASSERT_TRUE(m && m->players && !m->ball);
  ASSERT_EQ(m->players->players.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m->players->players[i].teammate, r.players[i].teammate);
    EXPECT_EQ(m->players->players[i].unum, r.players[i].unum);
    EXPECT_LE((m->players->players[i].pos - r.players[i].pos).cwiseAbs().maxCoeff(), kPlayersStep / 2 + 1e-9);
  }
  r.players.resize(1);
  const auto one = decode(*encode(r));
  ASSERT_TRUE(one && one->players);
  EXPECT_EQ(one->players->players.size(), 1u);
}

TEST(SayCodec, OutOfRangeValuesAreClampedAndBadContentRefused) {
  BallReport b;
  b.pos = {80, -50};
  b.vel = {9, -9};
  const auto m = decode(*encode(b));
  ASSERT_TRUE(m && m->ball);
  EXPECT_NEAR(m->ball->pos.x(), 54.0, 1e-9);
  EXPECT_NEAR(m->ball->vel.y(), -3.0, 1e-9);
  b.pos = {NAN, 0};
  EXPECT_FALSE(encode(b));
  b.pos = {0, 0};
  b.pass_receiver = 12;
  EXPECT_FALSE(encode(b));
  b.pass_receiver = 0;
  EXPECT_FALSE(encode(b, 9));  // the server's say_msg_size is shorter: nothing said
  PlayersReport r;
  EXPECT_FALSE(encode(r));
  r.players = {{true, 0, {0, 0}}};
  EXPECT_FALSE(encode(r));
}

TEST(SayCodec, ForeignAndMalformedTextIsIgnored) {
  for (const char* s : {"", "hello", "abcdefghijk", "a b(c)d e)", "0123456789\n", "zzzzzzzzzz", "----------"})
    EXPECT_FALSE(decode(s)) << s;
  // Every valid message decodes; text beyond the encoders' range does not.
  EXPECT_TRUE(decode(*encode(BallReport{})));
}

TEST(SayCodec, SigmaClasses) {
  EXPECT_EQ(ball_sigma_class(0.05), 0);
  EXPECT_EQ(ball_sigma_class(0.2), 1);
  EXPECT_EQ(ball_sigma_class(0.5), 2);
  EXPECT_EQ(ball_sigma_class(40), 3);
  EXPECT_GT(heard_ball_sigma(0), 0.1);
  EXPECT_LT(heard_ball_sigma(0), 0.11);
}

}  // namespace
}  // namespace parallax::comm
