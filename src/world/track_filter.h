// One object's position estimate behind one interface, so the baseline (B0) and the denoiser
// run on the same sightings: predict one cycle, observe a sighting, read estimate and region.
#pragma once

#include <memory>
#include <optional>

#include "geom/polygon.h"
#include "world/reach_table.h"
#include "world/truncated_gaussian.h"
#include "world/vision_band.h"

namespace parallax::world {

// One sighting of a ball or player, in our frame.
struct Sighting {
  geom::Vec2 origin{0, 0};      // the observer's estimated position
  double dir = 0;               // global direction of the sighting (degrees)
  double dir_halfwidth = 0.5;   // rounding plus the head estimate's uncertainty
  Band band;                    // exact band of true distances (before the self margin); with
                                // gaussian_see a kGaussianBandK-sigma confidence band
  double self_margin = 0;       // widening for the self estimate's uncertainty (metres)
  // gaussian_see: the printed distance's likelihood, which the denoiser weights the band by (the
  // quantised model's likelihood is flat on the band, so it needs none).
  std::optional<GaussianDistance> gauss;
  // Measured velocity (post-decay, global) from dist_chg/dir_chg, with 1-sigma errors along and
  // across the line of sight.
  std::optional<geom::Vec2> vel;
  double vel_sigma_along = 0, vel_sigma_across = 0;

  // The band's middle, or with gaussian_see the printed distance (the gaussian band's middle
  // lies k^2 c^2 beyond it: about 11 cm at 20 m).
  geom::Vec2 centre() const { return origin + geom::polar(gauss ? gauss->printed : band.mid(), dir); }
  // The likelihood over positions (our frame) for truncated_moments; empty without gaussian_see.
  LogLikelihood log_likelihood() const;
  geom::ConvexPolygon region() const;
};

// How the object moves between cycles: the ball, or a player of a known (or default) type.
struct Motion {
  bool ball = false;
  double decay = 0.4;          // ball_decay or player_decay
  double rand = 0.1;           // ball_rand or player_rand
  const ReachTable* reach = nullptr;  // players: reach of their type
  std::optional<double> body;  // players: global body direction when seen lately
  int body_age = 0;            // cycles since that body direction was seen
  bool kickable = false;       // ball: some player may touch it this cycle
  // Ball: a push we know of this cycle (our own kick, noise-free), added to the velocity before
  // the step; and a collision with us (the server reverses the velocity to -0.1 of itself).
  std::optional<geom::Vec2> accel;
  bool collided = false;
  double speed_max = 3.0;      // ball_speed_max, the cap on a pushed velocity
  bool frozen = false;         // nothing moves (before kick-off)
};

class TrackFilter {
 public:
  virtual ~TrackFilter() = default;
  virtual std::unique_ptr<TrackFilter> clone() const = 0;

  // Advance one cycle without a sighting.
  virtual void predict(const Motion& m) = 0;
  // Update with this cycle's sighting (after predict).
  virtual void observe(const Sighting& s, const Motion& m) = 0;
  // A heard or otherwise external position, with its 1-sigma error (communication hook). One
  // that contradicts the estimate replaces it when `may_replace` (our own sighting is old), and
  // is ignored otherwise (what we saw ourselves just now wins over what we are told).
  virtual void hear(const geom::Vec2& pos, double sigma, const std::optional<geom::Vec2>& vel,
                    bool may_replace = true) = 0;
  // Move the estimate (e.g. out of the view cone where the object was not seen).
  virtual void relocate(const geom::Vec2& pos, double sigma) = 0;
  // Start again from a known spot at rest (the referee placed the ball there), its 1-sigma
  // error per axis: what was known before no longer applies.
  virtual void place(const geom::Vec2& pos, double sigma) = 0;

  virtual geom::Vec2 pos() const = 0;
  virtual geom::Vec2 vel() const = 0;  // post-decay velocity, as the server prints it
  virtual double pos_sigma() const = 0;
  // 1-sigma error per axis of vel() (m/cycle).
  virtual double vel_sigma() const = 0;
  virtual geom::ConvexPolygon region() const = 0;
};

enum class Estimator { kBaseline, kDenoiser };

std::unique_ptr<TrackFilter> make_filter(Estimator e, const Sighting& first, const Motion& m);

}  // namespace parallax::world
