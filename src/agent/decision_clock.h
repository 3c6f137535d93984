// When to decide in a cycle. A cycle starts when sense_body arrives (time freezes in stoppages,
// so the time stamp cannot say it). In real time we decide as soon as this cycle's see is in, or
// after a short wait when no see is due; in synch mode we decide at (think) and answer (done).
// Pure logic with no clock of its own: the runner owns the timers, so this is testable.
#pragma once

namespace parallax::agent {

struct DecisionClockConfig {
  bool synch_mode = false;
  int see_wait_ms = 40;   // longest wait for a see that is due this cycle
  int hear_wait_ms = 5;   // wait for the cycle's hear messages when no see is due
};

class DecisionClock {
 public:
  enum class Action { kNone, kDecide, kArmTimer };

  explicit DecisionClock(DecisionClockConfig cfg = {}) : cfg_(cfg) {}

  void set_synch_mode(bool on) { cfg_.synch_mode = on; }
  bool synch_mode() const { return cfg_.synch_mode; }

  // A sense_body opened a new cycle; `see_interval` is 1, 2 or 3 cycles for the current view.
  Action on_sense_body(int see_interval);
  // A see arrived.
  Action on_see();
  // (think) arrived (synch mode): decide now if not done yet; the runner then sends (done).
  Action on_think();
  // The runner's timer armed by kArmTimer expired.
  Action on_timer();
  // The runner decided this cycle.
  void mark_decided() { decided_ = true; }

  // Milliseconds for the timer requested by kArmTimer.
  int timer_ms() const { return timer_ms_; }
  bool decided() const { return decided_; }
  long cycle() const { return cycle_; }

 private:
  DecisionClockConfig cfg_;
  long cycle_ = 0;
  long last_see_cycle_ = -1000;
  bool decided_ = true;  // nothing to decide before the first sense_body
  bool see_this_cycle_ = false;
  int timer_ms_ = 0;
};

}  // namespace parallax::agent
