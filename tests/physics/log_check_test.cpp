// The step model against a whole recorded match: every checked step inside the noise bounds,
// and enough steps of each kind checked that the claim means something.
#include <gtest/gtest.h>

#include "physics/log_check.h"
#include "support/shared_data.h"

namespace parallax::physics {
namespace {

TEST(LogCheck, Match01StaysInsideTheServerNoiseBounds) {
  const auto dir = test::shared_data_dir() / "match-01";
  if (!std::filesystem::exists(dir / "match.rcg.gz")) GTEST_SKIP() << "no recorded match at " << dir;
  const auto rcg = replay::read_rcg((dir / "match.rcg.gz").string());
  const auto rcl = replay::read_rcl((dir / "match.rcl.gz").string());
  ASSERT_TRUE(rcg && rcl);
  const CheckReport r = check_match(*rcg, *rcl);
  EXPECT_EQ(r.total_out_of_bounds(), 0) << format_report(r)
                                        << (r.violations.empty() ? "" : r.violations.front());
  EXPECT_GT(r.step_pairs, 6000);
  EXPECT_GT(r[StepKind::kFreeBall].checked, 4000);
  EXPECT_GT(r[StepKind::kKick].checked, 800);
  EXPECT_GT(r[StepKind::kDash].checked, 60000);
  EXPECT_GT(r[StepKind::kTurn].checked, 40000);
  EXPECT_GT(r[StepKind::kTurnNeck].checked, 100000);
  EXPECT_GT(r[StepKind::kStamina].checked, 100000);
  EXPECT_GT(r[StepKind::kCollision].checked, 500);
  // The bounds are tight: the worst steps use most of the noise radius, so a wrong decay or
  // dash rate would show up as out-of-bound steps.
  EXPECT_GT(r[StepKind::kDash].max_ratio, 0.9);
  EXPECT_GT(r[StepKind::kFreeBall].max_ratio, 0.9);
  // Exclusions stay a small minority.
  long excluded = 0;
  for (const auto& [why, n] : r.excluded) excluded += n;
  EXPECT_LT(excluded, 1000) << format_report(r);
}

}  // namespace
}  // namespace parallax::physics
