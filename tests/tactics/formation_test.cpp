#include "tactics/formation.h"

#include <gtest/gtest.h>

#include <fstream>

namespace parallax::tactics {
namespace {

TEST(Formation, ShippedFileMatchesBuiltInAndIsLegalAtKickOff) {
  std::string error;
  const auto f = Formation::load(std::string(PARALLAX_SOURCE_DIR) + "/formations/default.conf", error);
  ASSERT_TRUE(f.has_value()) << error;
  const Formation builtin = Formation::default_formation();
  for (int u = 1; u <= 11; ++u) {
    for (bool ours : {true, false}) {
      const auto p = f->kickoff_position(u, ours);
      EXPECT_EQ(p, builtin.kickoff_position(u, ours));
      EXPECT_LT(p.x(), 0.0) << "player " << u << " must start in our half";
      if (!ours) {
        EXPECT_GE(p.norm(), 9.15) << "player " << u << " inside the centre circle";
      }
    }
  }
  EXPECT_EQ(f->slot(1).role, Role::kGoalie);
}

TEST(Formation, PositionFollowsTheBallWithinBounds) {
  const Formation f = Formation::default_formation();
  const auto centre = f.position(10, {0, 0});
  const auto attack = f.position(10, {40, 20});
  EXPECT_GT(attack.x(), centre.x());
  EXPECT_GT(attack.y(), centre.y());
  EXPECT_LE(attack.x(), f.slot(10).max_x);
  const auto deep = f.position(2, {-60, 0});
  EXPECT_GE(deep.x(), f.slot(2).min_x);
  EXPECT_LE(std::abs(f.position(5, {0, 300}).y()), 32.0);
}

TEST(Formation, RejectsIncompleteOrMalformedFiles) {
  std::string error;
  EXPECT_FALSE(Formation::parse("1 goalie 0 0 0 0 0 0 0 0\n", error).has_value());
  EXPECT_NE(error.find("player 2"), std::string::npos);
  EXPECT_FALSE(Formation::parse("1 keeper 0 0 0 0 0 0 0 0\n", error).has_value());
  EXPECT_FALSE(Formation::parse("1 goalie 0 0 0\n", error).has_value());
  EXPECT_FALSE(Formation::load("/nonexistent/formation.conf", error).has_value());
}

}  // namespace
}  // namespace parallax::tactics
