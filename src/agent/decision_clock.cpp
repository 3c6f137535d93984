#include "agent/decision_clock.h"

namespace parallax::agent {

DecisionClock::Action DecisionClock::on_sense_body(int see_interval) {
  ++cycle_;
  decided_ = false;
  see_this_cycle_ = false;
  if (cfg_.synch_mode) return Action::kNone;  // (think) comes after the see
  // v18 synchronous see: the server's counter sends a see every `see_interval` cycles.
  const bool see_due = cycle_ - last_see_cycle_ >= see_interval;
  timer_ms_ = see_due ? cfg_.see_wait_ms : cfg_.hear_wait_ms;
  return Action::kArmTimer;
}

DecisionClock::Action DecisionClock::on_see() {
  last_see_cycle_ = cycle_;
  see_this_cycle_ = true;
  if (cfg_.synch_mode || decided_) return Action::kNone;
  return Action::kDecide;
}

DecisionClock::Action DecisionClock::on_think() {
  cfg_.synch_mode = true;  // (think) is only ever sent in synch mode
  return decided_ ? Action::kNone : Action::kDecide;
}

DecisionClock::Action DecisionClock::on_timer() {
  if (cfg_.synch_mode || decided_) return Action::kNone;
  return Action::kDecide;
}

}  // namespace parallax::agent
