// The sweep for a lost ball (neither seen nor heard of for kBallLostAfter cycles, look.h).
//
// A wide view (180 degrees) with the head at one end of the neck's range (+-90) sees the half
// circle on that side of the body; the neck goes to the other end once a see has come with it
// at this one. Two sees then cover the whole circle round a body that keeps its direction (in
// synch mode a wide view sees every third cycle: the circle in six cycles).
//
// Before, the neck moved by 90 every cycle and the body turned 60 a cycle: with a see every
// third cycle the heads the sees came with repeated, two directions 90 degrees apart, and a
// player of a recorded match (rec1, match 1, our no. 6, cycles 3039-3116) searched for 78 cycles
// with the ball behind him, up to 38 m from his estimate.
#pragma once

namespace parallax::tactics {

class BallSearch {
 public:
  // The neck angle (body frame) to hold after this cycle's commands. `now` is this cycle and
  // `last_see` the cycle of the last see (both counted as WorldModel::last_see_cycle counts);
  // a search that was not running last cycle starts at the end on the side of `prefer_sign`
  // (where the lost ball is believed to be: +1 the neck_max side).
  double neck(long now, long last_see, double neck_min, double neck_max, int prefer_sign = 1);

 private:
  int end_ = 1;             // +1: neck_max, -1: neck_min
  long sent_at_ = -1;       // the cycle the neck was sent to this end
  long last_call_ = -1000;  // the last cycle of the search
};

}  // namespace parallax::tactics
