// The statistics line's think-time figures: wall time over every decision, CPU time beside it,
// and the on-ball decisions (the chain search's cycles) on their own.
#include "agent/runtime_stats.h"

#include <sstream>

#include <gtest/gtest.h>

namespace parallax::agent {
namespace {

TEST(RuntimeStats, OnBallThinkTimeCountsOnlyTheCyclesWithTheBallKickable) {
  RuntimeStats s;
  for (int i = 0; i < 98; ++i) s.on_decision(1.0, true, true, 0.8, false);
  s.on_decision(9.0, true, true, 2.5, true);
  s.on_decision(7.0, true, true, 2.4, true);
  EXPECT_EQ(s.on_ball_decisions(), 2);
  EXPECT_DOUBLE_EQ(s.think_percentile(0.5), 1.0);
  EXPECT_DOUBLE_EQ(s.think_percentile(0.99), 9.0);
  EXPECT_DOUBLE_EQ(s.on_ball_percentile(0.5), 9.0);  // the upper of two
  EXPECT_DOUBLE_EQ(s.on_ball_percentile(0.0), 7.0);
  EXPECT_NEAR(s.cpu_percentile(0.5), 0.8, 1e-6);
  EXPECT_NEAR(s.cpu_percentile(0.99), 2.5, 1e-6);
  std::ostringstream line;
  s.print(line, "T-1");
  EXPECT_NE(line.str().find("on-ball decisions 2 think ms median 9.000 p99 9.000"), std::string::npos) << line.str();
  EXPECT_NE(line.str().find("think cpu ms median 0.800 p99 2.500"), std::string::npos) << line.str();
}

TEST(RuntimeStats, NoDecisionsGiveZeros) {
  RuntimeStats s;
  EXPECT_EQ(s.on_ball_decisions(), 0);
  EXPECT_DOUBLE_EQ(s.on_ball_percentile(0.99), 0.0);
  EXPECT_DOUBLE_EQ(s.cpu_percentile(0.99), 0.0);
}

}  // namespace
}  // namespace parallax::agent
