#include "tactics/ball_search.h"

namespace parallax::tactics {

double BallSearch::neck(long now, long last_see, double neck_min, double neck_max, int prefer_sign) {
  if (now - last_call_ > 1) {
    // A new search.
    end_ = prefer_sign >= 0 ? 1 : -1;
    sent_at_ = now;
  } else if (last_see > sent_at_) {
    // A see has come with the head at this end (the neck sent at sent_at_ holds from the next
    // cycle on): the other half circle next.
    end_ = -end_;
    sent_at_ = now;
  }
  last_call_ = now;
  return end_ > 0 ? neck_max : neck_min;
}

}  // namespace parallax::tactics
