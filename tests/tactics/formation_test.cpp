#include "tactics/formation.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace parallax::tactics {
namespace {

namespace fs = std::filesystem;
using geom::Vec2;
const std::string kShipped = std::string(PARALLAX_SOURCE_DIR) + "/formations";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// HELIOS base's formation files, where a checkout is found: $PARALLAX_HELIOS_BASE, else
// ../ext/helios-base beside the project (where ../shared/tools/build-reference.sh puts it).
fs::path helios_formations() {
  const char* env = std::getenv("PARALLAX_HELIOS_BASE");
  const fs::path root = env ? fs::path(env) : fs::path(PARALLAX_SOURCE_DIR) / ".." / "ext" / "helios-base";
  return root / "src" / "formations-dt";
}

TEST(Formation, ShippedFilesLoadAndWriteBackUnchanged) {
  std::string error;
  const auto set = FormationSet::load_dir(kShipped, error);
  ASSERT_TRUE(set.has_value()) << error;
  for (int s = 0; s < static_cast<int>(Shape::kCount); ++s) {
    const fs::path p = fs::path(kShipped) / file_name(static_cast<Shape>(s));
    const std::string text = read(p);
    const auto data = parse_formation(text, error);
    ASSERT_TRUE(data.has_value()) << p << ": " << error;
    EXPECT_EQ(write_formation(*data), text) << p;
  }
  EXPECT_EQ(set->goalie_unum(), 1);
  EXPECT_EQ(set->role(2), Role::kDefender);
  EXPECT_EQ(set->role(7), Role::kMidfielder);
  EXPECT_EQ(set->role(10), Role::kForward);
}

TEST(Formation, HeliosBaseFilesLoadAndWriteBackUnchanged) {
  const fs::path dir = helios_formations();
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no helios-base checkout at " << dir << " (set PARALLAX_HELIOS_BASE)";
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".conf") continue;
    ++files;
    std::string error;
    const auto f = Formation::load(e.path().string(), error);
    ASSERT_TRUE(f.has_value()) << e.path() << ": " << error;
    EXPECT_EQ(write_formation(f->data()), read(e.path())) << e.path();
  }
  EXPECT_GE(files, 10);
  std::string error;
  const auto normal = Formation::load((dir / "normal-formation.conf").string(), error);
  ASSERT_TRUE(normal.has_value()) << error;
  EXPECT_EQ(normal->role(1), Role::kGoalie);
  EXPECT_EQ(normal->data().samples.size(), 115u);
  // A sample's own ball position gives the sample (its first: ball (54.5, -36), player 11 at (46.28, -14)).
  EXPECT_NEAR((normal->position(11, {54.5, -36.0}) - Vec2(46.28, -14.0)).norm(), 0.0, 1e-9);
}

TEST(Formation, InterpolationReturnsSamplesAndIsContinuous) {
  const FormationSet set = FormationSet::builtin();
  const Formation& f = set.get(Shape::kNormal);
  for (const auto& s : f.data().samples)
    for (int u = 1; u <= 11; ++u) EXPECT_NEAR((f.position(u, s.ball) - s.players[static_cast<std::size_t>(u - 1)]).norm(), 0.0, 1e-6);
  // Small steps of the ball move nobody far, across every triangle edge on the way (and out of
  // the samples' hull beyond the corner flags).
  for (int u = 1; u <= 11; ++u) {
    Vec2 prev = f.position(u, {-58.0, -40.0});
    for (int i = 1; i <= 4000; ++i) {
      const Vec2 ball(-58.0 + 116.0 * i / 4000.0, -40.0 + 80.0 * i / 4000.0 + 10.0 * std::sin(i * 0.01));
      const Vec2 p = f.position(u, ball);
      EXPECT_LT((p - prev).norm(), 0.2) << "player " << u << " at ball " << ball.transpose();
      prev = p;
    }
  }
}

TEST(Formation, PositionsFollowTheBallAndKeepOutOfTheGoalArea) {
  const FormationSet set = FormationSet::builtin();
  const Formation& f = set.get(Shape::kNormal);
  EXPECT_GT(f.position(10, {40, 20}).x(), f.position(10, {0, 0}).x());
  EXPECT_GT(f.position(10, {40, 20}).y(), f.position(10, {0, 0}).y());
  for (int u = 2; u <= 11; ++u) {
    const Vec2 p = f.position(u, {-52.0, 0.0});
    EXPECT_FALSE(p.x() < -47.0 && std::abs(p.y()) < 9.16) << "player " << u << " in the goal area";
  }
  EXPECT_LE(std::abs(f.position(5, {0, 300}).y()), 33.5);
  // Defense stands deeper than normal, offense further up.
  EXPECT_LT(set.get(Shape::kDefense).position(2, {0, 0}).x(), f.position(2, {0, 0}).x());
  EXPECT_GT(set.get(Shape::kOffense).position(9, {0, 0}).x(), f.position(9, {0, 0}).x());
}

TEST(Formation, DefendersAndMidfieldersStayGoalSideOfTheBallInOurHalf) {
  // The shipped defense formation (the files the players read), for balls all over our half:
  // the back four at least 3 m nearer our goal line than the ball (or at the goal area's front),
  // the midfield not upfield of it, down to the box (within 1 m: the samples are interpolated).
  std::string error;
  const auto set = FormationSet::load_dir(kShipped, error);
  ASSERT_TRUE(set.has_value()) << error;
  const Formation& f = set->get(Shape::kDefense);
  for (double bx = -50.0; bx <= -5.0; bx += 2.5)
    for (double by = -32.0; by <= 32.0; by += 4.0) {
      const Vec2 ball(bx, by);
      for (int u = 2; u <= 8; ++u) {
        const Vec2 p = f.position(u, ball);
        const bool defender = u <= 5;
        const double floor = defender ? -46.0 : u == 6 ? -44.0 : -41.0;
        const double want = std::max(floor, bx - (defender ? 3.0 : 0.0));
        EXPECT_LE(p.x(), want + 1.0) << "player " << u << " ball (" << bx << ", " << by << ")";
      }
    }
  // A ball at our box's corner: the centre backs in the box, not out at its edge.
  EXPECT_LT(f.position(2, {-45.0, 25.0}).x(), -44.0);
  EXPECT_LT(f.position(3, {-45.0, 25.0}).x(), -44.0);
}

TEST(Formation, KickOffPositionsAreLegal) {
  const FormationSet set = FormationSet::builtin();
  for (int u = 1; u <= 11; ++u)
    for (bool ours : {true, false}) {
      const auto p = set.kickoff_position(u, ours);
      EXPECT_LT(p.x(), 0.0) << "player " << u << " must start in our half";
      if (!ours) {
        EXPECT_GE(p.norm(), 9.15) << "player " << u << " inside the centre circle";
      }
    }
}

TEST(Formation, ShapeFollowsThePlayModeAndWhoWinsTheBall) {
  using rcss::PlayMode;
  using K = rcss::PlayModeKind;
  const auto L = rcss::Side::kLeft, R = rcss::Side::kRight;
  const Vec2 mid(0, 0);
  EXPECT_EQ(shape_for(PlayMode{K::kPlayOn, {}}, L, mid, 3, 10), Shape::kOffense);
  EXPECT_EQ(shape_for(PlayMode{K::kPlayOn, {}}, L, mid, 10, 3), Shape::kDefense);
  EXPECT_EQ(shape_for(PlayMode{K::kPlayOn, {}}, L, mid, 5, 6), Shape::kNormal);
  EXPECT_EQ(shape_for(PlayMode{K::kBeforeKickOff, {}}, L, mid, -1, -1), Shape::kBeforeKickOff);
  EXPECT_EQ(shape_for(PlayMode{K::kKickIn, L}, L, mid, -1, -1), Shape::kKickInOurs);
  EXPECT_EQ(shape_for(PlayMode{K::kCornerKick, R}, L, mid, -1, -1), Shape::kSetPlayTheirs);
  EXPECT_EQ(shape_for(PlayMode{K::kGoalKick, L}, L, mid, -1, -1), Shape::kGoalKickOurs);
  EXPECT_EQ(shape_for(PlayMode{K::kGoalKick, L}, R, mid, -1, -1), Shape::kGoalKickTheirs);
  // Their offside is our free kick; our goalie's catch is a free kick in our area.
  EXPECT_EQ(shape_for(PlayMode{K::kOffside, R}, L, mid, -1, -1), Shape::kSetPlayOurs);
  EXPECT_EQ(shape_for(PlayMode{K::kFreeKick, L}, L, Vec2(-47, 3), -1, -1), Shape::kGoalKickOurs);
  EXPECT_EQ(shape_for(PlayMode{K::kFreeKick, R}, L, Vec2(47, 3), -1, -1), Shape::kGoalKickTheirs);
  EXPECT_EQ(shape_for(PlayMode{K::kFoulCharge, L}, L, mid, -1, -1), Shape::kSetPlayTheirs);
}

TEST(Formation, BadFilesAreRefusedSayingWhy) {
  std::string error;
  const std::string good = write_formation(builtin_formation_data(Shape::kNormal));
  ASSERT_TRUE(parse_formation(good, error).has_value()) << error;
  EXPECT_FALSE(parse_formation("{ not json", error).has_value());
  EXPECT_NE(error.find("not JSON"), std::string::npos);
  auto expect_error = [&](const std::string& from, const std::string& to, const std::string& says) {
    std::string text = good;
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::string why;
    EXPECT_FALSE(parse_formation(text, why).has_value()) << from;
    EXPECT_NE(why.find(says), std::string::npos) << why;
  };
  expect_error("\"DelaunayTriangulation\"", "\"Voronoi\"", "unknown method");
  expect_error("\"type\" : \"DF\"", "\"type\" : \"XX\"", "role 2");
  expect_error("\"number\" : 3,", "\"number\" : 2,", "repeated");
  expect_error("\"4\" : {", "\"4x\" : {", "sample 0: no \"4\"");
  expect_error("\"ball\" : { \"x\" : -45.00, \"y\" : -36.00 }", "\"ball\" : { \"x\" : -54.50, \"y\" : -36.20 }", "within");

  // A directory with one file missing or broken names that file.
  const fs::path dir = fs::temp_directory_path() / "parallax_formation_test";
  fs::create_directories(dir);
  for (int s = 0; s < static_cast<int>(Shape::kCount); ++s)
    std::ofstream(dir / file_name(static_cast<Shape>(s))) << write_formation(builtin_formation_data(static_cast<Shape>(s)));
  EXPECT_TRUE(FormationSet::load_dir(dir.string(), error).has_value()) << error;
  std::ofstream(dir / "offense.conf") << "{}";
  EXPECT_FALSE(FormationSet::load_dir(dir.string(), error).has_value());
  EXPECT_NE(error.find("offense.conf"), std::string::npos) << error;
  fs::remove(dir / "offense.conf");
  EXPECT_FALSE(FormationSet::load_dir(dir.string(), error).has_value());
  EXPECT_NE(error.find("offense.conf: cannot read"), std::string::npos) << error;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace parallax::tactics
