// Self localisation: per candidate head angle, intersect the flags' exact regions, weight the
// candidates by the dead-reckoned prior's mass inside, and take the prior's mean in the region.
#include "world/self_localizer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "rcss/landmarks.h"
#include "world/truncated_gaussian.h"

namespace parallax::world {

using geom::ConvexPolygon;
using geom::Vec2;

namespace {
// Direction from the player towards a line, when inside the pitch (server frame).
double line_normal_global(char which, const Vec2& server_pos) {
  switch (which) {
    case 'l': return server_pos.x() > -52.5 ? 180.0 : 0.0;
    case 'r': return server_pos.x() < 52.5 ? 0.0 : 180.0;
    case 't': return server_pos.y() > -34.0 ? -90.0 : 90.0;
    default: return server_pos.y() < 34.0 ? 90.0 : -90.0;
  }
}

Vec2 landmark_pos(int index, bool flip) {
  const Vec2 p = rcss::landmark(index).pos;
  return flip ? Vec2(-p) : p;
}

// Weighted mean of the positions the flags imply (the fallback when regions do not meet).
std::optional<Vec2> mean_position(const rcss::SeeMsg& see, bool flip, double head) {
  Vec2 sum(0, 0);
  double wsum = 0;
  for (const auto& lm : see.landmarks) {
    if (!lm.index) continue;
    const double w = 1.0 / std::max(1.0, lm.rel.dist * lm.rel.dist);
    sum += w * (landmark_pos(*lm.index, flip) - geom::polar(lm.rel.dist, head + lm.rel.dir));
    wsum += w;
  }
  if (wsum == 0) return std::nullopt;
  return Vec2(sum / wsum);
}

const rcss::SeenLine* nearest_line(const rcss::SeeMsg& see) {
  const rcss::SeenLine* best = nullptr;
  for (const auto& l : see.lines)
    if (!best || l.dist < best->dist) best = &l;
  return best;
}
}  // namespace

std::optional<double> head_from_line(const rcss::SeenLine& line, const Vec2& pos, bool flip) {
  const Vec2 server_pos = flip ? Vec2(-pos) : pos;
  const double n = line_normal_global(line.which, server_pos);
  const double s = line.dir > 0 ? line.dir - 90.0 : line.dir + 90.0;
  double head = n - s;
  if (flip) head += 180.0;
  return geom::normalize_deg(head);
}

// The true distances a flag's printed distance allows. With a v18 focus point (`focus`, in the
// head frame) flags are quantised against it too (rcssserver VisualSenderPlayerV1::
// calcNoisyDistLandmark: the focus distance is the flag's distance from the focus point).
static Band flag_band(const rcss::SeenLandmark& lm, const Vec2& focus) {
  if (focus.squaredNorm() < 1e-12) return invert_distance(lm.rel.dist, 0.01);
  return invert_distance_focus(lm.rel.dist, 0.01, focus, lm.rel.dir, 0.5);
}

GaussianDistance FlagGaussian::for_flag(double printed, double head, const Vec2& focus) const {
  GaussianDistance g;
  g.printed = printed;
  g.rate = rate;
  g.focus_rate = focus_rate;
  if (focus.squaredNorm() >= 1e-12) g.focus = geom::rotate(focus, head);
  return g;
}

std::vector<Band> flag_bands(const rcss::SeeMsg& see, const Vec2& focus) {
  std::vector<Band> out;
  out.reserve(see.landmarks.size());
  for (const auto& lm : see.landmarks) out.push_back(lm.index ? flag_band(lm, focus) : Band{0, 0});
  return out;
}

ConvexPolygon flag_region(const rcss::SeeMsg& see, bool flip, double head, double dir_half, const Vec2& focus,
                          const FlagGaussian* gauss, const std::vector<Band>* bands) {
  ConvexPolygon region;
  bool first = true;
  const bool cached = bands && bands->size() == see.landmarks.size();
  for (std::size_t i = 0; i < see.landmarks.size(); ++i) {
    const auto& lm = see.landmarks[i];
    if (!lm.index) continue;
    const Band b = gauss    ? gaussian_band(gauss->for_flag(lm.rel.dist, head, focus), head + lm.rel.dir, dir_half,
                                            kGaussianFlagBandK)
                   : cached ? (*bands)[i]
                            : flag_band(lm, focus);
    // The observer is at flag - polar(r, head + dir): a sector around the flag, facing back.
    const double back = head + lm.rel.dir + 180.0;
    const ConvexPolygon s = ConvexPolygon::sector(landmark_pos(*lm.index, flip), b.lo, b.hi,
                                                  back - dir_half, back + dir_half);
    region = first ? s : region.intersect(s);
    first = false;
    if (region.empty()) break;
  }
  return region;
}

LogLikelihood flag_log_likelihood(const rcss::SeeMsg& see, bool flip, double head, const Vec2& focus,
                                  const FlagGaussian& gauss) {
  std::vector<std::pair<Vec2, GaussianDistance>> flags;
  for (const auto& lm : see.landmarks)
    if (lm.index) flags.emplace_back(landmark_pos(*lm.index, flip), gauss.for_flag(lm.rel.dist, head, focus));
  return [flags = std::move(flags)](const Vec2& p) {
    double sum = 0;
    for (const auto& [pos, g] : flags) sum += g.log_likelihood(pos - p);
    return sum;
  };
}

void SelfLocalizer::predict(const Vec2& displacement, double sigma) {
  if (!std::isfinite(displacement.x()) || !std::isfinite(displacement.y())) return;
  mean_ += displacement;
  cov_ += Eigen::Matrix2d::Identity() * (sigma * sigma);
}

void SelfLocalizer::reset(const Vec2& pos, double sigma) {
  mean_ = pos;
  cov_ = Eigen::Matrix2d::Identity() * sigma * sigma;
  has_prior_ = true;
}

std::optional<SelfFix> SelfLocalizer::update(const rcss::SeeMsg& see, bool flip,
                                             const AngleBand& head_prior,
                                             const std::optional<Vec2>& pos_guess,
                                             const FlagGaussian* gauss) {
  // The flags' bands once for every candidate head below (with a focus point each is a bisection).
  const std::vector<Band> bands = gauss ? std::vector<Band>() : flag_bands(see, focus_);
  const std::vector<Band>* bp = gauss ? nullptr : &bands;
  // 1. Head interval: from the nearest line (rounded to a degree), cut by the prediction.
  AngleBand head = head_prior;
  if (const auto* line = nearest_line(see)) {
    Vec2 rough = pos_guess.value_or(Vec2(0, 0));
    if (head_prior.known()) rough = mean_position(see, flip, head_prior.centre).value_or(rough);
    double h = *head_from_line(*line, rough, flip);
    if (auto p = mean_position(see, flip, h)) h = *head_from_line(*line, *p, flip);
    // Near a line (or outside the pitch) the side is ambiguous and the head may be off by 180
    // or belong to the other line: keep the first candidate the flags agree with.
    if (flag_region(see, flip, h, 1.0, focus_, gauss, bp).empty()) {
      for (const auto& l : see.lines) {
        for (double turn : {0.0, 180.0}) {
          const double c = geom::normalize_deg(*head_from_line(l, rough, flip) + turn);
          if (!flag_region(see, flip, c, 1.0, focus_, gauss, bp).empty()) {
            h = c;
            goto found;
          }
        }
      }
    }
  found:
    const AngleBand from_line{h, 0.5};
    if (estimator_ == Estimator::kBaseline || !head_prior.known()) {
      head = from_line;
    } else {
      const double d = geom::angle_diff_deg(head_prior.centre, h);
      const double lo = std::max(-0.5, d - head_prior.half), hi = std::min(0.5, d + head_prior.half);
      head = lo <= hi ? AngleBand{geom::normalize_deg(h + 0.5 * (lo + hi)), 0.5 * (hi - lo)} : from_line;
    }
  }
  if (!head.known()) return std::nullopt;

  // 2. B0: the positions consistent with every flag's band, averaged. The head from the line is
  // itself only known to +-0.5 degrees, so each flag's direction band is widened by that much.
  if (estimator_ == Estimator::kBaseline) {
    SelfFix fix;
    fix.head = head.centre;
    fix.head_half = head.half;
    fix.region = flag_region(see, flip, head.centre, 0.5 + head.half, focus_, gauss, bp);
    if (fix.region.area() > 0) {
      fix.pos = fix.region.centroid();
    } else if (auto p = mean_position(see, flip, head.centre)) {
      fix.pos = *p;
    } else {
      return std::nullopt;
    }
    fix.pos_sigma = 0.1;
    reset(fix.pos, 0.1);
    return fix;
  }

  // 3. Denoiser: candidate heads across the interval, each weighted by the prior mass in its
  // flag region; the estimate is the weighted mean of the prior's mean inside each region.
  const int n = head.half < 0.02 ? 1 : 15;
  struct Cand {
    double head;
    ConvexPolygon region;
    Moments m;
  };
  std::vector<Cand> cands;
  cands.reserve(n);
  const double prior_sigma = std::sqrt(std::max(0.0, 0.5 * cov_.trace()));
  const bool use_prior = has_prior_ && prior_sigma < 5.0;
  for (int i = 0; i < n; ++i) {
    const double h = n == 1 ? head.centre : head.centre - head.half + head.half * 2.0 * i / (n - 1);
    ConvexPolygon r = flag_region(see, flip, h, 0.5, focus_, gauss, bp);
    if (r.area() <= 0) continue;
    const double axis = geom::dir_deg(r.vertices().front() - r.centroid());
    // gaussian_see: the flags' likelihood weights the region (and its mass the candidate).
    const LogLikelihood lik = gauss ? flag_log_likelihood(see, flip, h, focus_, *gauss) : LogLikelihood();
    Moments m = truncated_moments(r, mean_, cov_, axis, !use_prior, &lik, 8, 8);
    if (!m.ok) continue;
    if (!use_prior && !gauss) m.log_mass = std::log(r.area());
    cands.push_back({h, std::move(r), m});
  }
  if (cands.empty() && use_prior) {
    // The prediction disagrees with every candidate (a collision, a referee move): flags only.
    has_prior_ = false;
    return update(see, flip, head, pos_guess, gauss);
  }
  SelfFix fix;
  if (cands.empty()) {
    const auto p = mean_position(see, flip, head.centre);
    if (!p) return std::nullopt;
    fix.pos = *p;
    fix.head = head.centre;
    fix.head_half = std::max(head.half, 0.5);
    fix.pos_sigma = 0.3;
    reset(fix.pos, 0.3);
    return fix;
  }
  double max_l = -1e300;
  for (const auto& c : cands) max_l = std::max(max_l, c.m.log_mass);
  double wsum = 0, hsum = 0, hmin = 1e9, hmax = -1e9;
  Vec2 psum(0, 0);
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (const auto& c : cands) {
    const double w = std::exp(c.m.log_mass - max_l);
    const double dh = geom::angle_diff_deg(c.head, head.centre);
    wsum += w;
    hsum += w * dh;
    psum += w * c.m.mean;
    second += w * (c.m.cov + c.m.mean * c.m.mean.transpose());
    if (w > 1e-3) hmin = std::min(hmin, dh), hmax = std::max(hmax, dh);
  }
  fix.pos = psum / wsum;
  fix.head = geom::normalize_deg(head.centre + hsum / wsum);
  const double step = n == 1 ? 0.0 : head.half * 2.0 / (n - 1);
  fix.head_half = std::max(0.2, 0.5 * (hmax - hmin) + 0.5 * step);
  mean_ = fix.pos;
  cov_ = second / wsum - fix.pos * fix.pos.transpose();
  cov_ = 0.5 * (cov_ + cov_.transpose()).eval();
  cov_ += Eigen::Matrix2d::Identity() * 1e-6;
  has_prior_ = true;
  fix.pos_sigma = sigma();
  fix.region = cands.front().region;
  return fix;
}

}  // namespace parallax::world
