#include "agent/decision_clock.h"

#include <gtest/gtest.h>

namespace parallax::agent {
namespace {

using Action = DecisionClock::Action;

TEST(DecisionClock, RealTimeDecidesOnTheDueSeeOnce) {
  DecisionClock clock;
  // First cycle: a see is due (none seen yet), so wait long for it.
  ASSERT_EQ(clock.on_sense_body(2), Action::kArmTimer);
  EXPECT_EQ(clock.timer_ms(), 40);
  EXPECT_EQ(clock.on_see(), Action::kDecide);
  clock.mark_decided();
  EXPECT_EQ(clock.on_timer(), Action::kNone);  // the timer must not decide a second time
  // Next cycle with normal view: no see due, decide after the short hear wait.
  ASSERT_EQ(clock.on_sense_body(2), Action::kArmTimer);
  EXPECT_EQ(clock.timer_ms(), 5);
  EXPECT_EQ(clock.on_timer(), Action::kDecide);
  clock.mark_decided();
  // A late see in a decided cycle does not decide again.
  EXPECT_EQ(clock.on_see(), Action::kNone);
}

TEST(DecisionClock, SeeIntervalFollowsViewWidth) {
  DecisionClock clock;
  clock.on_sense_body(1);
  clock.on_see();
  clock.mark_decided();
  clock.on_sense_body(1);  // narrow: a see every cycle
  EXPECT_EQ(clock.timer_ms(), 40);
  clock.on_see();
  clock.mark_decided();
  clock.on_sense_body(3);  // wide: next see in three cycles
  EXPECT_EQ(clock.timer_ms(), 5);
  clock.mark_decided();
  clock.on_sense_body(3);
  EXPECT_EQ(clock.timer_ms(), 5);
  clock.mark_decided();
  clock.on_sense_body(3);
  EXPECT_EQ(clock.timer_ms(), 40);
}

TEST(DecisionClock, MissingSeeStillDecidesByTimer) {
  DecisionClock clock;
  clock.on_sense_body(1);
  EXPECT_EQ(clock.on_timer(), Action::kDecide);
}

TEST(DecisionClock, SynchModeDecidesOnlyAtThink) {
  DecisionClockConfig cfg;
  cfg.synch_mode = true;
  DecisionClock clock(cfg);
  EXPECT_EQ(clock.on_sense_body(2), Action::kNone);
  EXPECT_EQ(clock.on_see(), Action::kNone);
  EXPECT_EQ(clock.on_think(), Action::kDecide);
  clock.mark_decided();
  EXPECT_EQ(clock.on_think(), Action::kNone);
}

TEST(DecisionClock, ThinkSwitchesToSynchMode) {
  DecisionClock clock;
  clock.on_sense_body(2);
  EXPECT_EQ(clock.on_think(), Action::kDecide);
  EXPECT_TRUE(clock.synch_mode());
  clock.mark_decided();
  EXPECT_EQ(clock.on_sense_body(2), Action::kNone);
}

}  // namespace
}  // namespace parallax::agent
