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

// gaussian_see's flag distances for this observer (GaussianObservation::calcDistLandmark):
// sigma = d * land_dist_noise_rate + fd * land_focus_dist_noise_rate of his own player type, fd
// measured from the focus point (Player::focusPoint(), our position when focus_dist is 0).
struct FlagGaussian {
  double rate = 0.00125, focus_rate = 0.00125;
  // The model of one flag printed at `printed`, seen with global head `head` and the focus point
  // `focus` in the head frame (GaussianDistance::focus is then relative to us in our frame).
  GaussianDistance for_flag(double printed, double head, const geom::Vec2& focus) const;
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
  // A see: `head_prior` is what body and neck tracking predicts for the head. With `gauss` the
  // flags' distances are gaussian_see samples: each flag gives a kGaussianFlagBandK-sigma band
  // (with the focus point of set_focus) and the candidates are weighted by the flags' likelihood.
  std::optional<SelfFix> update(const rcss::SeeMsg& see, bool flip, const AngleBand& head_prior,
                                const std::optional<geom::Vec2>& pos_guess,
                                const FlagGaussian* gauss = nullptr);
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
// `focus`: the see's focus point in the head frame (zero: at the observer). With `gauss`, each
// flag's distance band is its gaussian_see confidence band instead. `bands`: the quantised bands
// of see.landmarks, index for index, when already computed (they do not depend on the head).
geom::ConvexPolygon flag_region(const rcss::SeeMsg& see, bool flip, double head, double dir_half = 0.5,
                                const geom::Vec2& focus = geom::Vec2::Zero(), const FlagGaussian* gauss = nullptr,
                                const std::vector<Band>* bands = nullptr);
// The quantised distance band of every landmark of the see (focus: head frame).
std::vector<Band> flag_bands(const rcss::SeeMsg& see, const geom::Vec2& focus);
// gaussian_see: the log-likelihood of the see's flag distances for an observer at a point (our
// frame) with head `head` and the focus point `focus` (head frame).
LogLikelihood flag_log_likelihood(const rcss::SeeMsg& see, bool flip, double head, const geom::Vec2& focus,
                                  const FlagGaussian& gauss);

}  // namespace parallax::world
