// Reference mode: the world model measured against a fullstate, in our frame on either side;
// the fullstate itself never reaches the world model (play mode, types, positions unchanged).
#include "world/reference.h"

#include <gtest/gtest.h>

#include <sstream>

#include "support/server_messages.h"

namespace parallax::world {
namespace {

using test::parse;

std::string fullstate(int t, const std::string& pmode, double bx, double by, const std::string& players) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "(fullstate %d (pmode %s) (vmode high normal) (count 0 0 0 0 0 0 0 0 0) "
                "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (score 0 0) ((b) %.2f %.2f 0 0) ",
                t, pmode.c_str(), bx, by);
  return std::string(buf) + players + ")";
}

std::string fs_player(char side, int unum, double x, double y, int type = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "((p %c %d %d) %.2f %.2f 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)) ",
                side, unum, type, x, y);
  return buf;
}

WorldModel seeing(const std::string& init) {
  WorldModel wm("Parallax");
  wm.on_message(parse(init));
  for (int t = 1; t <= 3; ++t) {
    wm.on_message(parse(test::sb(t)));
    std::string see = test::make_see(t, {-20, 0}, 0.0, {-10, 5});
    see.insert(see.size() - 1, " ((p \"HELIOS\" 9) 20.1 0 0 0 0 0)");
    wm.on_message(parse(see));
  }
  return wm;
}

TEST(Reference, ErrorsAgainstTheTruthInOurFrame) {
  WorldModel wm = seeing("(init l 5 play_on)");
  // The truth: us at (-20, 0), the ball 1 m from our estimate, their 9 where we see him, and
  // their 4 somewhere we never saw (counted as not known).
  const auto truth = std::get<rcss::FullStateMsg>(
      parse(fullstate(3, "play_on", -10.0, 6.0,
                      fs_player('l', 5, -20, 0) + fs_player('r', 9, 0.1, 0) + fs_player('r', 4, 30, 20))));
  const ReferenceErrors e = compare_to_fullstate(wm, truth);
  EXPECT_LT(e.self, 0.2);
  ASSERT_TRUE(e.ball);
  EXPECT_NEAR(*e.ball, 1.0, 0.3);
  EXPECT_EQ(e.opponents_total, 2);
  EXPECT_EQ(e.opponents_known, 1);
  EXPECT_LT(e.opponents, 0.6);
  EXPECT_EQ(e.near_total, 1);  // their 9 is within 20 m of the ball, their 4 is not
  EXPECT_EQ(e.near_known, 1);
  ReferenceSummary s;
  s.add(e);
  std::ostringstream out;
  s.print(out, "Parallax-5");
  EXPECT_NE(out.str().find("opponents"), std::string::npos);
}

TEST(Reference, RightSideIsFlippedIntoOurFrame) {
  WorldModel wm = seeing("(init r 5 play_on)");
  // The same sightings from the right side: the server's (-20, 0) is (20, 0) in our frame.
  const auto truth = std::get<rcss::FullStateMsg>(parse(fullstate(3, "play_on", -10.0, 5.0, fs_player('r', 5, -20, 0))));
  const ReferenceErrors e = compare_to_fullstate(wm, truth);
  EXPECT_LT(geom::dist(wm.self().pos, Vec2(20, 0)), 0.2);
  EXPECT_LT(e.self, 0.2);
  ASSERT_TRUE(e.ball);
  EXPECT_LT(*e.ball, 0.5);
}

TEST(Reference, TheTruthDoesNotReachTheWorldModel) {
  WorldModel wm = seeing("(init l 5 play_on)");
  const Vec2 ball = wm.ball().pos;
  wm.on_message(parse(fullstate(4, "corner_kick_r", 30.0, 30.0, fs_player('r', 9, 40, 30, 7))));
  EXPECT_EQ(wm.game().play_mode().kind, rcss::PlayModeKind::kPlayOn);
  EXPECT_EQ(wm.game().their_type_id(9), -1);
  EXPECT_LT(geom::dist(wm.ball().pos, ball), 1e-9);
}

}  // namespace
}  // namespace parallax::world
