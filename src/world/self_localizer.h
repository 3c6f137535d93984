// Self localisation from one see: each flag sighting is an exact region of observer positions
// (its distance band times its direction band); their intersection, per candidate head angle,
// is fused with the dead-reckoned prediction (denoiser) or simply averaged (B0).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "geom/polygon.h"
#include "geom/vec2.h"
#include "rcss/messages.h"
#include "world/track_filter.h"

namespace parallax::world {

// A closed interval of angles [centre - half, centre + half], degrees.
struct AngleBand {
  double centre = 0, half = 180;
  bool known() const { return half < 179; }
};

struct SelfFix {
  geom::Vec2 pos{0, 0};
  double head = 0;            // global head direction
  double head_half = 0.5;     // half width of the head interval it leaves
  double pos_sigma = 0.1;     // 1-sigma position error (per axis)
  geom::ConvexPolygon region; // the flags' intersection (empty when none)
};

class SelfLocalizer {
 public:
  explicit SelfLocalizer(Estimator e = Estimator::kDenoiser) : estimator_(e) {}

  // Dead reckoning: this step's displacement and its 1-sigma error per axis.
  void predict(const geom::Vec2& displacement, double sigma);
  // Moves the prediction (a referee move, a correction of the last displacement's direction).
  void shift(const geom::Vec2& d) { mean_ += d; }
  // A see: `head_prior` is what body and neck tracking predicts for the head.
  std::optional<SelfFix> update(const rcss::SeeMsg& see, bool flip, const AngleBand& head_prior,
                                const std::optional<geom::Vec2>& pos_guess);
  void reset(const geom::Vec2& pos, double sigma);
  // The v18 focus point of the next see, in the head frame (x along the view's centre); zero
  // (the default) puts it at the observer.
  void set_focus(const geom::Vec2& head_frame) { focus_ = head_frame; }

  const geom::Vec2& mean() const { return mean_; }
  double sigma() const { return std::sqrt(std::max(0.0, 0.5 * cov_.trace())); }
  bool has_prior() const { return has_prior_; }

 private:
  Estimator estimator_;
  bool has_prior_ = false;
  geom::Vec2 focus_{0, 0};
  geom::Vec2 mean_{0, 0};
  Eigen::Matrix2d cov_ = Eigen::Matrix2d::Identity() * 100;
};

// Head direction implied by a line sighting when standing at `pos` (our frame).
std::optional<double> head_from_line(const rcss::SeenLine& line, const geom::Vec2& pos, bool flip);

// Observer positions consistent with every flag for head `head` (our frame); empty when none.
// `focus`: the see's focus point in the head frame (zero: at the observer).
geom::ConvexPolygon flag_region(const rcss::SeeMsg& see, bool flip, double head, double dir_half = 0.5,
                                const geom::Vec2& focus = geom::Vec2::Zero());

}  // namespace parallax::world
