// Communication through the world model: a heard ball narrows a stale track or replaces a wrong
// one, foreign and own messages are ignored, the nearest player says the ball (and a kicker the
// ball he kicked, with the receiver), the others say the players they see, and everyone attends
// to the teammate nearest the ball.
#include <gtest/gtest.h>

#include <set>

#include "comm/hearing.h"
#include "comm/say_codec.h"
#include "comm/say_policy.h"
#include "rcss/commands.h"
#include "support/server_messages.h"
#include "world/world_model.h"

namespace parallax::comm {
namespace {

using test::parse;
using world::Estimator;
using world::WorldModel;
using world::WorldModelConfig;

// Player `unum` (left side) at `me` facing +x, having seen the ball at `ball` for three cycles.
WorldModel seeing(int unum, const geom::Vec2& me, const geom::Vec2& ball, Estimator e = Estimator::kDenoiser,
                  const std::string& extra = "") {
  WorldModel wm("Parallax", WorldModelConfig{e});
  wm.on_message(parse("(init l " + std::to_string(unum) + " play_on)"));
  for (int t = 1; t <= 3; ++t) {
    wm.on_message(parse(test::sb(t)));
    std::string see = test::make_see(t, me, 0.0, ball);
    if (!extra.empty()) see.insert(see.size() - 1, extra);
    wm.on_message(parse(see));
    wm.on_commands_sent({});
  }
  return wm;
}

rcss::HearMsg heard_from(int unum, const std::string& text, int t = 4) {
  const auto m = parse("(hear " + std::to_string(t) + " 30 our " + std::to_string(unum) + " \"" + text + "\")");
  return std::get<rcss::HearMsg>(m);
}

TEST(Hearing, TheParserKeepsEveryCodecCharacter) {
  const std::string text = "<>?*/+-_.Z";
  const auto h = heard_from(7, text);
  EXPECT_EQ(h.sender, rcss::HearSender::kOurPlayer);
  EXPECT_EQ(h.text, text);
}

TEST(Hearing, AHeardBallNarrowsAStaleTrack) {
  for (auto e : {Estimator::kBaseline, Estimator::kDenoiser}) {
    WorldModel wm = seeing(5, {-20, 0}, {-10, 5}, e);
    // Twelve cycles without a see: the region grows.
    for (int t = 4; t <= 15; ++t) {
      wm.on_message(parse(test::sb(t)));
      wm.on_commands_sent({});
    }
    const double before = wm.ball().pos_sigma;
    const double area_before = wm.ball_region().area();
    BallReport b;
    b.pos = {-10.3, 5.2};
    b.sigma_class = 0;
    EXPECT_TRUE(apply_heard(heard_from(7, *encode(b), 15), wm));
    EXPECT_LT(geom::dist(wm.ball().pos, geom::Vec2(-10.3, 5.2)), 0.3) << static_cast<int>(e);
    EXPECT_EQ(wm.ball().heard_age, 0);
    EXPECT_EQ(wm.ball().info_age(), 0);
    if (e == Estimator::kDenoiser) {
      EXPECT_LT(wm.ball().pos_sigma, before);
      EXPECT_LT(wm.ball_region().area(), area_before);
    }
  }
}

TEST(Hearing, AHeardBallFarFromThePredictionReplacesItUnlessWeJustSawIt) {
  WorldModel wm = seeing(5, {-20, 0}, {-10, 5});
  BallReport b;
  b.pos = {25, -20};  // kicked far away out of our sight
  b.vel = {1.5, 0.5};
  // Seen last cycle: our own eyes win over a contradicting report.
  wm.on_message(parse(test::sb(4)));
  EXPECT_TRUE(apply_heard(heard_from(9, *encode(b), 4), wm));
  EXPECT_LT(geom::dist(wm.ball().pos, geom::Vec2(-10, 5)), 0.5);
  // Two cycles without a look: the report replaces the estimate.
  wm.on_message(parse(test::sb(5)));
  EXPECT_TRUE(apply_heard(heard_from(9, *encode(b), 5), wm));
  EXPECT_LT(geom::dist(wm.ball().pos, geom::Vec2(25, -20)), 0.2);
  EXPECT_LT(geom::dist(wm.ball().vel, geom::Vec2(1.5, 0.5)), 0.1);
}

TEST(Hearing, OwnForeignAndGarbledMessagesAreIgnored) {
  WorldModel wm = seeing(5, {-20, 0}, {-10, 5});
  const geom::Vec2 before = wm.ball().pos;
  BallReport b;
  b.pos = {30, 30};
  const std::string text = *encode(b);
  EXPECT_FALSE(apply_heard(heard_from(5, text), wm));  // our own number
  EXPECT_FALSE(apply_heard(std::get<rcss::HearMsg>(parse("(hear 4 self \"" + text + "\")")), wm));
  EXPECT_FALSE(apply_heard(std::get<rcss::HearMsg>(parse("(hear 4 -20 opp \"" + text + "\")")), wm));
  EXPECT_FALSE(apply_heard(heard_from(7, "hello"), wm));
  EXPECT_FALSE(apply_heard(heard_from(7, "zzzzzzzzzz"), wm));
  EXPECT_LT(geom::dist(wm.ball().pos, before), 1e-9);
}

TEST(Hearing, APassAnnouncedToUsIsRemembered) {
  WorldModel wm = seeing(8, {0, 0}, {-10, 5});
  BallReport b;
  b.pos = {-9, 5};
  b.vel = {2, 0};
  b.pass_receiver = 8;
  ASSERT_TRUE(apply_heard(heard_from(4, *encode(b)), wm));
  ASSERT_TRUE(wm.heard_pass_receiver());
  EXPECT_EQ(*wm.heard_pass_receiver(), 8);
  for (int t = 5; t <= 25; ++t) wm.on_message(parse(test::sb(t)));
  EXPECT_FALSE(wm.heard_pass_receiver());  // old news
}

TEST(Hearing, HeardPlayersBecomeNumberedTracks) {
  WorldModel wm = seeing(5, {-20, 0}, {-10, 5});
  PlayersReport r;
  r.players = {{false, 9, {10, -3}}, {true, 2, {-30, 10}}, {true, 5, {40, 40}}};
  ASSERT_TRUE(apply_heard(heard_from(7, *encode(r)), wm));
  bool nine = false, two = false;
  for (const auto& o : wm.opponents()) nine = nine || (o.unum == 9 && geom::dist(o.pos, geom::Vec2(10, -3)) < 0.5);
  for (const auto& t : wm.teammates()) two = two || (t.unum == 2 && geom::dist(t.pos, geom::Vec2(-30, 10)) < 0.5);
  EXPECT_TRUE(nine);
  EXPECT_TRUE(two);
  EXPECT_LT(geom::dist(wm.self().pos, geom::Vec2(-20, 0)), 0.5);  // not moved by a report of us
}

TEST(Hearing, AHeardNumberAdoptsTheAnonymousTrackThere) {
  // An opponent seen too far to read his number, 40 m straight ahead; a teammate names him.
  WorldModel wm = seeing(5, {-20, 0}, {-10, 5}, Estimator::kDenoiser, " ((p \"HELIOS\") 40 0)");
  ASSERT_EQ(wm.opponents().size(), 1u);
  ASSERT_EQ(wm.opponents()[0].unum, 0);
  const geom::Vec2 seen = wm.opponents()[0].pos;
  PlayersReport r;
  r.players = {{false, 9, seen + geom::Vec2(0.8, -0.5)}};
  ASSERT_TRUE(apply_heard(heard_from(7, *encode(r)), wm));
  ASSERT_EQ(wm.opponents().size(), 1u);  // one player, not a ghost beside him
  EXPECT_EQ(wm.opponents()[0].unum, 9);
  EXPECT_LT(geom::dist(wm.opponents()[0].pos, seen + geom::Vec2(0.8, -0.5)), 0.8);
}

TEST(SayPolicy, TheNearestSaysTheBallTheOthersThePlayers) {
  // We are 3 m from the ball and nobody of ours is known nearer: we say the ball as it will be
  // next cycle.
  WorldModel near = seeing(6, {-13, 4}, {-10, 5});
  const auto text = choose_say(near, 0);
  ASSERT_TRUE(text);
  const auto m = decode(*text);
  ASSERT_TRUE(m && m->ball);
  EXPECT_LT(geom::dist(m->ball->pos, near.ball_next().pos), 0.1);
  // A teammate seen right at the ball: he is nearest and tells us of it, we say players,
  // ourselves among them.
  WorldModel far = seeing(6, {-30, 4}, {-10, 5}, Estimator::kDenoiser, " ((p \"Parallax\" 9) 19.1 3 0 0 0 0)");
  EXPECT_EQ(world::nearest_teammate_to_ball(far), 9);
  EXPECT_EQ(attention_target(far), 9);
  BallReport told;
  told.pos = far.ball().pos;
  told.vel = far.ball().vel;
  ASSERT_TRUE(apply_heard(heard_from(9, *encode(told), 3), far));
  const auto m2 = decode(*choose_say(far, 0));
  ASSERT_TRUE(m2 && m2->players);
  bool me = false;
  for (const auto& p : m2->players->players) me = me || (p.teammate && p.unum == 6);
  EXPECT_TRUE(me);
  // When we are nearest we attend to the second nearest.
  WorldModel nearest = seeing(6, {-11, 5}, {-10, 5}, Estimator::kDenoiser, " ((p \"Parallax\" 9) 10.0 3 0 0 0 0)");
  EXPECT_EQ(attention_target(nearest), 9);
}

TEST(SayPolicy, WhenTheNearestTellsNothingWhoeverSeesTheBallSaysIt) {
  // Our no. 9 is nearer to the ball, but nobody has told us of it (he has lost it: kicked past
  // him): we see it, so we say it.
  WorldModel wm = seeing(6, {-30, 4}, {-10, 5}, Estimator::kDenoiser, " ((p \"Parallax\" 9) 19.1 3 0 0 0 0)");
  ASSERT_EQ(world::nearest_teammate_to_ball(wm), 9);
  ASSERT_GE(wm.ball().heard_age, 2);
  const auto m = decode(*choose_say(wm, 0));
  ASSERT_TRUE(m && m->ball);
  EXPECT_LT(geom::dist(m->ball->pos, wm.ball_next().pos), 0.1);
}

TEST(SayPolicy, WithTheBallUntoldWeListenToTheSecondNearestEveryOtherCycle) {
  // No. 9 at the ball, no. 10 a little farther; we lose sight of the ball and hear nothing.
  WorldModel wm = seeing(6, {-30, 4}, {-10, 5}, Estimator::kDenoiser,
                         " ((p \"Parallax\" 9) 19.1 3 0 0 0 0) ((p \"Parallax\" 10) 17 8 0 0 0 0)");
  ASSERT_EQ(world::nearest_teammate_to_ball(wm), 9);
  ASSERT_EQ(world::nearest_teammate_to_ball(wm, 9), 10);
  EXPECT_EQ(attention_target(wm), 9);  // the ball just seen: the nearest
  std::set<int> heard;
  for (int t = 4; t <= 7; ++t) {
    wm.on_message(parse(test::sb(t)));
    heard.insert(attention_target(wm));
  }
  EXPECT_EQ(heard, (std::set<int>{9, 10}));
}

TEST(SayPolicy, AKickerSaysTheKickedBallAndItsReceiver) {
  WorldModel wm = seeing(6, {0, 0}, {0.6, 0});
  ASSERT_TRUE(wm.ball_kickable());
  wm.on_commands_sent({rcss::cmd::kick(80, 0)});
  const auto next = wm.ball_next();
  EXPECT_GT(next.vel.x(), 1.0);  // the kick is in it
  const auto m = decode(*choose_say(wm, 10));
  ASSERT_TRUE(m && m->ball);
  EXPECT_EQ(m->ball->pass_receiver, 10);
  EXPECT_LT(geom::dist(m->ball->vel, next.vel), 0.05);
  EXPECT_LT(geom::dist(m->ball->pos, next.pos), 0.1);
}

// Our tackle is a kick for the back-pass rule: the tackler says it like a pass, with the
// receiver, whether or not the ball is in his kickable area, and with the largest error (the
// tackle may fail, and its push is not in the estimate). Heard, it is a teammate's kick.
TEST(SayPolicy, ATacklerSaysHisTackleLikeAPass) {
  WorldModel wm = seeing(4, {0, 0}, {1.6, 0});
  ASSERT_FALSE(wm.ball_kickable());
  if (const auto before = choose_say(wm, 1)) {  // no tackle, no receiver
    const auto d = decode(*before);
    EXPECT_FALSE(d && d->ball && d->ball->pass_receiver == 1);
  }
  wm.on_commands_sent({rcss::cmd::tackle(0, false)});
  ASSERT_TRUE(wm.tackled_now());
  const auto m = decode(*choose_say(wm, 1));
  ASSERT_TRUE(m && m->ball);
  EXPECT_EQ(m->ball->pass_receiver, 1);
  EXPECT_EQ(m->ball->sigma_class, 3);
  WorldModel goalie = seeing(1, {-48, 0}, {-30, 0});
  const auto said = encode(*m->ball, 10);
  ASSERT_TRUE(said);
  ASSERT_TRUE(apply_heard(heard_from(4, *said), goalie));
  EXPECT_EQ(goalie.heard_pass_receiver(0), 1);
}

}  // namespace
}  // namespace parallax::comm
