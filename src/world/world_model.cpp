// World-model updates: sense_body dead-reckons self and predicts every track; see localises
// self, builds each sighting's exact region and hands it to the chosen estimator's tracks.
#include "world/world_model.h"

#include <algorithm>
#include <cmath>

#include "physics/ball_model.h"
#include "rcss/sexp.h"
#include "world/referee_ball.h"

namespace parallax::world {

using geom::polar;
using geom::Vec2;

namespace {
bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// A ball velocity known within this (m/cycle, 1-sigma per axis) counts as measured.
constexpr double kKnownVelSigma = 0.2;

// An interval for a value the server truncated toward zero (head_angle, speed dir).
AngleBand truncated(double printed) {
  if (printed > 0) return {printed + 0.5, 0.5};
  if (printed < 0) return {printed - 0.5, 0.5};
  return {0, 1};
}
}  // namespace

WorldModel::WorldModel(std::string team_name, WorldModelConfig config)
    : config_(config), game_(std::move(team_name)), localizer_(config.estimator),
      default_reach_(rcss::ServerParams{}, rcss::default_player_type(rcss::ServerParams{})) {}

const ReachTable& WorldModel::reach(int type_id) {
  auto it = reach_.find(type_id);
  if (it == reach_.end())
    it = reach_.emplace(type_id, ReachTable(game_.server(), game_.player_type(type_id))).first;
  return it->second;
}

const ReachTable* WorldModel::reach_ptr(int type_id) const {
  const auto it = reach_.find(type_id);
  return it == reach_.end() ? &default_reach_ : &it->second;
}

void WorldModel::on_message(const rcss::Message& msg) {
  const bool mode_changed = game_.on_message(msg);
  if (std::holds_alternative<rcss::InitMsg>(msg)) {
    self_ = SelfState{};
    gaussian_see_ = false;  // a new player on the server: gaussian_see is off until asked again
  } else if (auto* ok = std::get_if<rcss::OkMsg>(&msg)) {
    // Player::gaussian_see() answers "(ok gaussian_see)"; every see after it is gaussian
    // (VisualSenderPlayerV1::sendVisual picks the observation model at each see).
    if (ok->text == "gaussian_see") gaussian_see_ = true;
  } else if (std::holds_alternative<rcss::ServerParamMsg>(msg)) {
    reach_.clear();
    default_reach_ = ReachTable(game_.server(), game_.player_type(0));
  } else if (auto* pt = std::get_if<rcss::PlayerTypeMsg>(&msg)) {
    // Reach tables are computed once per type, when the type arrives.
    reach_.erase(pt->type.id);
    reach(pt->type.id);
    if (pt->type.id == 0) default_reach_ = reach_.at(0);
  } else if (auto* sb = std::get_if<rcss::SenseBodyMsg>(&msg)) {
    on_sense_body(*sb);
  } else if (auto* see = std::get_if<rcss::SeeMsg>(&msg)) {
    on_see(*see);
  }
  if (auto* h = std::get_if<rcss::HearMsg>(&msg); h && h->sender == rcss::HearSender::kReferee) {
    // "goalie_catch_ball_l": the free kick that follows is his, with the ball in his hands.
    const std::string prefix = "goalie_catch_ball_";
    if (h->text.rfind(prefix, 0) == 0) catch_side_ = rcss::parse_side(h->text.substr(prefix.size()));
  }
  if (mode_changed) {
    const auto kind = game_.play_mode().kind;
    // At a kick-off everyone is refreshed.
    if (kind == rcss::PlayModeKind::kBeforeKickOff) self_.recovery = 1.0;
    follow_referee();
    if (kind != rcss::PlayModeKind::kFreeKick && kind != rcss::PlayModeKind::kGoalieCatchBall) catch_side_.reset();
  }
}

void WorldModel::follow_referee() {
  if (!ball_filter_) return;
  PlacementInput in;
  in.mode = game_.play_mode();
  in.our_side = game_.side();
  in.estimate = ball_filter_->pos();
  in.estimate_sigma = ball_filter_->pos_sigma();
  in.corner_margin = game_.server().ckick_margin;
  in.ball_size = game_.server().ball_size;
  in.catcher_size = game_.server().player_size;
  if (catch_side_ && in.mode.kind == rcss::PlayModeKind::kFreeKick && in.mode.side == catch_side_) {
    if (*catch_side_ == game_.side() && game_.goalie()) {
      in.catcher_pos = self_.pos;
      in.catcher_body = self_.body;
    } else {
      // Their goalie (or ours, seen from a field player): the goalie track, else the ball stays.
      for (const auto& t : *catch_side_ == game_.side() ? mates_ : opps_)
        if (t.state.goalie && t.state.age < 10) {
          in.catcher_pos = t.filter->pos();
          if (t.state.body) in.catcher_body = *t.state.body;
        }
    }
  }
  if (const auto p = referee_ball_placement(in)) {
    ball_filter_->place(p->pos, p->sigma);
    ball_.age = std::min(ball_.age, 1);
    ball_.vel_age = std::min(ball_.vel_age, 1);
  } else if (ball_at_rest(in.mode.kind)) {
    // Kept where it is believed, but at rest.
    ball_filter_->place(in.estimate, std::max(in.estimate_sigma, 0.1));
  }
  refresh_public();
}

void WorldModel::on_commands_sent(const std::vector<rcss::Command>& cmds) {
  sent_turn_.reset();
  sent_neck_.reset();
  sent_kick_ = false;
  sent_tackle_ = false;
  sent_kick_accel_.reset();
  for (const auto& c : cmds) {
    if (c.kind == rcss::CommandKind::kTackle) sent_tackle_ = true;
    if (c.kind != rcss::CommandKind::kTurn && c.kind != rcss::CommandKind::kTurnNeck &&
        c.kind != rcss::CommandKind::kKick)
      continue;
    const auto e = rcss::read_sexp(c.text);
    if (c.kind == rcss::CommandKind::kKick) {
      sent_kick_ = true;
      // The kick's noise-free push, from where we believe ball and body are now, so that the
      // next cycles' estimate moves with it before the ball is seen again.
      if (e.value && e.value->items.size() == 3 && ball_kickable()) {
        const auto power = e.value->items[1].number(), dir = e.value->items[2].number();
        if (power && dir && std::isfinite(*power) && std::isfinite(*dir)) {
          physics::PlayerState me;
          me.pos = self_.pos;
          me.vel = self_.vel;
          me.body = self_.body;
          const physics::BallState b{ball_.pos, ball_.vel};
          sent_kick_accel_ = physics::kick_accel(game_.server(), game_.self_type(), me, b, *power, *dir);
        }
      }
      continue;
    }
    if (!e.value || e.value->items.size() != 2) continue;
    const auto m = e.value->items[1].number();
    if (!m || !std::isfinite(*m)) continue;
    (c.kind == rcss::CommandKind::kTurn ? sent_turn_ : sent_neck_) = *m;
  }
}

void WorldModel::on_sense_body(const rcss::SenseBodyMsg& sb) {
  const auto& sp = game_.server();
  const auto& type = game_.self_type();
  // --- head interval: body and neck changes since the last sense_body
  const AngleBand neck_sb = truncated(sb.head_angle);
  double neck = neck_sb.centre;
  if (last_sb_) {
    const bool turned = sb.turn_count != last_sb_->turn_count;
    const bool necked = sb.turn_neck_count != last_sb_->turn_neck_count;
    if (turned) {
      if (sent_turn_) {
        const double eff = *sent_turn_ / (1.0 + type.inertia_moment * self_.vel.norm());
        head_band_.centre += eff;
        head_band_.half += std::fabs(eff) * sp.player_rand + 0.01;
      } else {
        head_band_.half = 180;
      }
    }
    if (necked) {
      // The neck moves exactly by the command when we know it, else by the printed change.
      double dn = neck_sb.centre - self_.neck;
      double extra = 1.0;
      if (sent_neck_) {
        const double target = std::clamp(self_.neck + *sent_neck_, sp.minneckang, sp.maxneckang);
        dn = target - self_.neck;
        extra = 0.0;
        neck = target;
      }
      head_band_.centre += dn;
      head_band_.half += extra;
    } else {
      neck = self_.neck;
      if (std::fabs(neck - neck_sb.centre) > neck_sb.half + 1e-6) neck = neck_sb.centre;
    }
  }
  head_band_.centre = geom::normalize_deg(head_band_.centre);
  head_band_.half = std::min(head_band_.half, 180.0);
  if (!last_sb_ || !self_.localized) head_band_.half = 180;
  self_.neck = neck;
  if (head_band_.known()) self_.body = geom::normalize_deg(head_band_.centre - neck);

  // --- stamina model (recovery is not printed)
  if (sb.stamina <= sp.recover_dec_thr * sp.stamina_max)
    self_.recovery = std::max(sp.recover_min, self_.recovery - sp.recover_dec);
  self_.stamina = sb.stamina;
  self_.effort = sb.effort;
  self_.capacity = sb.capacity;
  self_.focus_dist = sb.focus_point_dist;
  self_.focus_dir = sb.focus_point_dir;
  self_.collided = sb.collision.ball || sb.collision.player || sb.collision.post;
  const rcss::ViewWidth w = sb.view_width;
  view_width_ = w;
  view_angle_ = sp.visible_angle * (w == rcss::ViewWidth::kNarrow ? 2.0 / 3 : w == rcss::ViewWidth::kWide ? 2.0 : 4.0 / 3);

  // --- dead reckoning: the printed speed is after decay, the step moved speed / decay
  const AngleBand sdir = truncated(sb.speed_dir);
  const double amount = sb.speed_amount;
  const Vec2 vel_rel = polar(amount, sdir.centre);
  self_.vel = geom::rotate(vel_rel, self_.head());
  const bool still = frozen() || !(type.player_decay > 0);
  last_disp_rel_ = still ? Vec2(0, 0) : Vec2(vel_rel / type.player_decay);
  disp_head_ = self_.head();
  if (!still) {
    const double s = (0.005 + amount * sdir.half * geom::kDeg2Rad) / std::sqrt(3.0) / type.player_decay;
    localizer_.predict(geom::rotate(last_disp_rel_, disp_head_), s + 0.002 + (self_.collided ? 0.3 : 0.0));
    self_.pos = localizer_.mean();
  }
  ++self_.pos_age;
  self_.pos_sigma = localizer_.sigma();

  // --- our last kick: the server counts only kicks it carries out, so a kick count that did not
  // rise means the ball was out of our kickable area (s20e: 76 of 435 kicks a match), and its push
  // must not move the estimate. Until the ball is seen again it is not taken to be kickable: a
  // second kick at the same estimate failed as well 17 times a match.
  if (sent_kick_ && last_sb_) {
    kick_failed_ = sb.kick_count == last_sb_->kick_count;
    if (kick_failed_) sent_kick_accel_.reset();
  }

  // A teammate's report of the ball heard this cycle describes it before the step that just ran:
  // if we touched it in that step (our kick, tackle or a collision), he could not know.
  touched_last_step_ = sb.collision.ball || ((sent_kick_ || sent_tackle_) && !kick_failed_);

  // --- predict every track one cycle
  if (ball_filter_) {
    ball_filter_->predict(ball_motion(sb.collision.ball));
    ++ball_.age;
    ++ball_.vel_age;
    if (ball_.heard_age < 1000) ++ball_.heard_age;
  }
  for (auto* list : {&mates_, &opps_}) {
    for (auto& t : *list) {
      t.filter->predict(player_motion(t));
      ++t.state.age;
      ++t.seen_age;
      ++t.state.body_age;
    }
    list->erase(std::remove_if(list->begin(), list->end(),
                               [&](const Track& t) {
                                 return t.state.age > (t.state.unum ? config_.forget_player_after : 10);
                               }),
                list->end());
  }
  last_sb_ = sb;
  sent_turn_.reset();
  sent_neck_.reset();
  sent_kick_ = false;
  sent_tackle_ = false;
  sent_kick_accel_.reset();
  refresh_public();
}

Motion WorldModel::ball_motion(bool collided) const {
  Motion m;
  m.ball = true;
  m.decay = game_.server().ball_decay;
  m.rand = game_.server().ball_rand;
  m.frozen = frozen();
  // A player close to the ball may kick, tackle or collide with it this cycle.
  const Vec2 b = ball_filter_ ? ball_filter_->pos() : ball_.pos;
  double nearest = geom::dist(b, self_.pos);
  for (const auto* list : {&mates_, &opps_})
    for (const auto& t : *list) nearest = std::min(nearest, geom::dist(b, t.filter->pos()) - 0.5 * t.filter->pos_sigma());
  m.kickable = nearest < 1.6 || sent_kick_;
  m.accel = sent_kick_accel_;
  m.collided = collided;
  m.speed_max = game_.server().ball_speed_max;
  return m;
}

Motion WorldModel::player_motion(const Track& t) const {
  Motion m;
  const int type_id = t.state.teammate ? game_.our_type_id(t.state.unum) : game_.their_type_id(t.state.unum);
  const ReachTable* r = reach_ptr(type_id < 0 ? 0 : type_id);
  m.reach = r;
  m.decay = game_.player_type(type_id < 0 ? 0 : type_id).player_decay;
  m.rand = game_.server().player_rand;
  if (t.state.body && t.state.body_age <= 3) {
    m.body = t.state.body;
    m.body_age = t.state.body_age;
  }
  m.frozen = frozen();
  return m;
}

Sighting WorldModel::make_sighting(const rcss::Polar& rel) const {
  Sighting s;
  s.origin = self_.pos;
  s.dir = geom::normalize_deg(self_.head() + rel.dir);
  s.dir_halfwidth = 0.5 + 0.5 * std::min(self_.head_half, 5.0);
  const bool focused = self_.focus_dist > 1e-6;
  const Vec2 focus = focused ? polar(self_.focus_dist, self_.head() + self_.focus_dir) : Vec2(0, 0);
  double rel_sigma = 0;  // gaussian_see: the distance's relative 1-sigma error
  if (gaussian_see_) {
    // GaussianObservation::calcDist: our own type's dist_noise_rate and focus_dist_noise_rate.
    const auto& type = game_.self_type();
    GaussianDistance g;
    g.printed = rel.dist;
    g.rate = type.dist_noise_rate;
    g.focus_rate = type.focus_dist_noise_rate;
    g.focus = focus;
    g.extra_sigma = std::min(self_.pos_sigma, 2.0);
    s.band = gaussian_band(g, s.dir, s.dir_halfwidth, kGaussianBandK);
    const double d = std::max(rel.dist, 0.1);
    rel_sigma = g.sigma_at(polar(d, s.dir)) / d;
    s.gauss = g;
  } else if (focused) {
    s.band = invert_distance_focus(rel.dist, game_.server().quantize_step, focus, s.dir, s.dir_halfwidth);
  } else {
    s.band = invert_distance(rel.dist, game_.server().quantize_step);
  }
  s.self_margin = 2.0 * std::min(self_.pos_sigma, 2.0) + 0.005;
  if (rel.dist_chg && rel.dir_chg && std::isfinite(*rel.dist_chg) && std::isfinite(*rel.dir_chg)) {
    const RelVelocity rv = gaussian_see_ ? relative_velocity_gaussian(rel.dist, *rel.dist_chg, *rel.dir_chg, rel_sigma)
                                         : relative_velocity(rel.dist, *rel.dist_chg, *rel.dir_chg);
    s.vel = Vec2(geom::rotate(rv.v, s.dir) + self_.vel);
    s.vel_sigma_along = rv.sigma_along;
    s.vel_sigma_across = rv.sigma_across + rel.dist * self_.head_half * geom::kDeg2Rad * 0.0;
  }
  return s;
}

FlagGaussian WorldModel::flag_gaussian() const {
  // GaussianObservation::calcDistLandmark: our own type's land_dist_noise_rate and
  // land_focus_dist_noise_rate (the focus point is the localiser's, set_focus).
  const auto& type = game_.self_type();
  FlagGaussian g;
  g.rate = type.land_dist_noise_rate;
  g.focus_rate = type.land_focus_dist_noise_rate;
  return g;
}

void WorldModel::on_see(const rcss::SeeMsg& see) {
  last_see_time_ = see.time;
  last_see_cycle_ = game_.cycles_sensed();
  update_self(see);
  if (!self_.localized) return;
  update_ball(see);
  update_players(see);
  check_view_cone();
  refresh_public();
}

void WorldModel::update_self(const rcss::SeeMsg& see) {
  std::optional<Vec2> guess;
  if (self_.localized) guess = self_.pos;
  const double head_before = self_.head();
  localizer_.set_focus(polar(self_.focus_dist, self_.focus_dir));
  const FlagGaussian fg = flag_gaussian();
  const auto fix = localizer_.update(see, flip(), head_band_, guess, gaussian_see_ ? &fg : nullptr);
  if (!fix) return;
  // The dead-reckoned step used the predicted head; redo its direction with the seen one.
  (void)head_before;
  self_.pos = fix->pos;
  self_.body = geom::normalize_deg(fix->head - self_.neck);
  self_.vel = geom::rotate(self_.vel, geom::angle_diff_deg(fix->head, head_before));
  self_.head_half = fix->head_half;
  self_.pos_sigma = fix->pos_sigma;
  head_band_ = AngleBand{fix->head, fix->head_half};
  self_.localized = true;
  self_.pos_age = 0;
}

void WorldModel::update_ball(const rcss::SeeMsg& see) {
  if (!see.ball) return;
  const Sighting s = make_sighting(see.ball->rel);
  const Motion m = ball_motion();
  if (!ball_filter_) ball_filter_ = make_filter(config_.estimator, s, m);
  else ball_filter_->observe(s, m);
  // Measured, or known as well from the step it made since the last sighting (a kick seen
  // from close by, where the see prints no velocity).
  if (s.vel || ball_filter_->vel_sigma() < kKnownVelSigma) ball_.vel_age = 0;
  ball_.age = 0;
  kick_failed_ = false;
  ball_.seen_dist = see.ball->rel.dist;
  ball_.seen_pos = s.centre();
}

void WorldModel::update_players(const rcss::SeeMsg& see) {
  for (auto* list : {&mates_, &opps_})
    for (auto& t : *list) {
      t.updated = false;
      t.state.kicking = t.state.tackling = false;
    }
  // Numbered sightings first, so that anonymous ones only compete for what is left.
  std::vector<const rcss::SeenPlayer*> order;
  for (const auto& sp : see.players) if (sp.team && sp.unum) order.push_back(&sp);
  for (const auto& sp : see.players) if (!(sp.team && sp.unum)) order.push_back(&sp);
  for (const rcss::SeenPlayer* sp : order) {
    const Sighting s = make_sighting(sp->rel);
    const Vec2 c = s.centre();
    if (!finite(c)) continue;
    const bool known_team = sp->team.has_value();
    const bool mate = known_team && *sp->team == game_.team_name();
    if (mate && sp->unum && *sp->unum == game_.unum()) continue;
    Track* track = nullptr;
    std::vector<Track>* home = mate ? &mates_ : &opps_;
    if (sp->unum) {
      for (auto& t : *home)
        if (t.state.unum == *sp->unum) track = &t;
      // An anonymous track close by was probably this player: adopt it.
      if (!track) {
        double best = 3.0;
        for (auto& t : *home) {
          const double d = geom::dist(t.filter->pos(), c);
          if (t.state.unum == 0 && !t.updated && d < best) best = d, track = &t;
        }
      }
    } else {
      double best = 1e9;
      for (auto* list : {&mates_, &opps_}) {
        if (known_team && list != home) continue;
        for (auto& t : *list) {
          if (t.updated) continue;
          const double gate = 2.5 + 2.0 * t.filter->pos_sigma() + 1.1 * t.state.age;
          const double d = geom::dist(t.filter->pos(), c);
          if (d < gate && d < best) best = d, track = &t, home = list;
        }
      }
      if (!known_team && !track) continue;  // a teamless player no track explains: skip
    }
    const Motion pm = track ? player_motion(*track) : Motion{};
    if (!track) {
      home->push_back(Track{});
      track = &home->back();
      track->state.teammate = mate;
      if (sp->unum) track->state.unum = *sp->unum;
      Motion m0 = player_motion(*track);
      track->filter = make_filter(config_.estimator, s, m0);
    } else {
      if (sp->unum) track->state.unum = *sp->unum;
      track->filter->observe(s, pm);
    }
    track->updated = true;
    track->state.age = 0;
    track->seen_age = 0;
    track->state.goalie = track->state.goalie || sp->goalie;
    if (sp->body_dir) {
      track->state.body = geom::normalize_deg(self_.head() + *sp->body_dir);
      track->state.body_age = 0;
    }
    track->state.kicking = sp->kicking;
    track->state.tackling = sp->tackling;
  }
  // A numbered track makes a nearby anonymous track of the same team redundant.
  for (auto* list : {&mates_, &opps_}) {
    std::vector<Track>& l = *list;
    std::vector<char> drop(l.size(), 0);
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (l[i].state.unum != 0 || l[i].updated) continue;
      for (const auto& t : l)
        if (t.state.unum != 0 && t.updated && geom::dist(t.filter->pos(), l[i].filter->pos()) < 2.0)
          drop[i] = 1;
    }
    std::size_t k = 0;
    for (std::size_t i = 0; i < l.size(); ++i)
      if (!drop[i]) l[k++] = std::move(l[i]);
    l.resize(k);
  }
}

void WorldModel::check_view_cone() {
  // What should have been seen and was not is somewhere else: move it just out of the cone.
  const double half = 0.5 * view_angle_;
  const double close = game_.server().visible_distance;
  // `sure`: the object is sensed within visible_distance whatever its error (the ball always
  // is, rcssserver sendBall); an uncertain ball estimate beside us had otherwise stayed there,
  // unseen, for 80 cycles, because its error made both tests below too timid.
  auto push_out = [&](TrackFilter& f, bool sure) {
    const Vec2 rel = f.pos() - self_.pos;
    const double d = rel.norm();
    if (!(d > 1e-6)) return;
    const double sig = f.pos_sigma();
    const double a = geom::angle_diff_deg(geom::dir_deg(rel), self_.head());
    double margin = std::atan2(std::min(sig, 3.0), d) * geom::kRad2Deg;
    if (sure) margin = std::min(margin, 0.5 * (half - 1.0));
    const bool in_cone = std::fabs(a) < half - 1.0 - margin && d < 100.0;
    const bool in_close = d < close - 0.2 - (sure ? 0.0 : sig);
    if (!in_cone && !in_close) return;
    Vec2 target = f.pos();
    if (in_cone) {
      const double edge = a >= 0 ? half + 1.0 : -half - 1.0;
      target = self_.pos + polar(std::max(d, close + 0.2), self_.head() + edge);
    } else {
      target = self_.pos + rel * ((close + 0.2) / d);
    }
    f.relocate(target, 0.5 + 0.3 * sig);
  };
  for (auto* list : {&mates_, &opps_})
    for (auto& t : *list)
      if (!t.updated && t.filter) push_out(*t.filter, false);
  if (ball_filter_ && ball_.age > 0) push_out(*ball_filter_, true);
}

void WorldModel::refresh_public() {
  if (ball_filter_) {
    ball_.pos = ball_filter_->pos();
    ball_.vel = ball_filter_->vel();
    ball_.pos_sigma = ball_filter_->pos_sigma();
  }
  auto copy = [](const std::vector<Track>& from, std::vector<PlayerState>& to) {
    to.clear();
    to.reserve(from.size());
    for (const auto& t : from) {
      PlayerState p = t.state;
      p.pos = t.filter->pos();
      p.vel = t.filter->vel();
      p.pos_sigma = t.filter->pos_sigma();
      to.push_back(p);
    }
  };
  copy(mates_, teammates_);
  copy(opps_, opponents_);
}

namespace {
// What a heard position starts a new track from: a disc of its error round it.
Sighting heard_sighting(const Vec2& pos, double sigma) {
  Sighting s;
  s.origin = pos;
  s.band = Band{0, sigma};
  s.dir_halfwidth = 179;
  return s;
}
}  // namespace

void WorldModel::hear_ball(const Vec2& pos, double sigma, const std::optional<Vec2>& vel) {
  if (!finite(pos) || !(sigma > 0)) return;
  if (!ball_filter_) ball_filter_ = make_filter(config_.estimator, heard_sighting(pos, sigma), ball_motion());
  // Our own touch in the last step is newer than his report: fused, a pass's velocity said by the
  // teammate who saw it coming had undone the collision that stopped it at our feet, and our
  // hold kicks, cancelling a speed it no longer had, sent it off at 1-2.6 m a cycle (s24e).
  if (touched_last_step_ && ball_.age <= 1) return;
  // Seen this cycle or the last: a contradicting report is older news than our own eyes.
  ball_filter_->hear(pos, sigma, vel, ball_.age > 1);
  if (ball_.age >= 1000) ball_.age = 999;
  ball_.heard_age = 0;
  refresh_public();
}

void WorldModel::hear_pass(int receiver) {
  if (receiver < 1 || receiver > 11) return;
  heard_pass_receiver_ = receiver;
  heard_pass_cycle_ = game_.cycles_sensed();
}

std::optional<int> WorldModel::heard_pass_receiver(int max_age) const {
  if (heard_pass_receiver_ == 0 || game_.cycles_sensed() - heard_pass_cycle_ > max_age) return std::nullopt;
  return heard_pass_receiver_;
}

WorldModel::BallNext WorldModel::ball_next() const {
  const auto& sp = game_.server();
  Vec2 v = ball_.vel;
  if (sent_kick_accel_) {
    v += *sent_kick_accel_;
    if (v.norm() > sp.ball_speed_max) v *= sp.ball_speed_max / v.norm();
  }
  BallNext n;
  n.pos = ball_.pos + v;
  n.vel = v * sp.ball_decay;
  return n;
}

// A player seen within this many cycles is not moved by a contradicting report (a teammate
// may have his number wrong).
constexpr int kTrustOwnSighting = 2;

void WorldModel::hear_player(bool teammate, int unum, const Vec2& pos, double sigma) {
  if (!finite(pos) || !(sigma > 0) || unum < 1 || unum > 11) return;
  auto& list = teammate ? mates_ : opps_;
  Track* track = nullptr;
  for (auto& t : list)
    if (t.state.unum == unum) track = &t;
  if (!track) {
    // An anonymous track close by was probably this player (seen too far to read his number).
    double best = 1e9;
    for (auto& t : list) {
      const double d = geom::dist(t.filter->pos(), pos);
      if (t.state.unum == 0 && d < 3.0 + 2.0 * t.filter->pos_sigma() && d < best) best = d, track = &t;
    }
    if (track) track->state.unum = unum;
  }
  if (track) {
    track->filter->hear(pos, sigma, std::nullopt, track->seen_age > kTrustOwnSighting);
  } else {
    Track t;
    t.state.teammate = teammate;
    t.state.unum = unum;
    t.filter = make_filter(config_.estimator, heard_sighting(pos, sigma), player_motion(t));
    t.filter->hear(pos, sigma, std::nullopt);
    list.push_back(std::move(t));
    track = &list.back();
  }
  // What we were told is as good as a look from afar: the track counts as fresh.
  track->state.age = std::min(track->state.age, 1);
  // Other anonymous tracks right there were this player too.
  const Vec2 at = track->filter->pos();
  list.erase(std::remove_if(list.begin(), list.end(),
                            [&](const Track& t) { return t.state.unum == 0 && geom::dist(t.filter->pos(), at) < 2.0; }),
             list.end());
  refresh_public();
}

geom::ConvexPolygon WorldModel::ball_region() const {
  return ball_filter_ ? ball_filter_->region() : geom::ConvexPolygon();
}

geom::ConvexPolygon WorldModel::player_region(bool teammate, int unum) const {
  for (const auto& t : teammate ? mates_ : opps_)
    if (t.state.unum == unum) return t.filter->region();
  return geom::ConvexPolygon();
}

int nearest_teammate_to_ball(const WorldModel& wm, int except, bool include_goalie) {
  const Vec2 ball = wm.ball().pos;
  const int me = wm.game().unum();
  int best = me == except ? 0 : me;
  double best_d = me != except && (include_goalie || !wm.game().goalie()) ? geom::dist(wm.self().pos, ball) : 1e9;
  for (const auto& t : wm.teammates()) {
    if (t.unum == 0 || t.unum == except || t.age > 5 || (!include_goalie && t.goalie)) continue;
    const double d = geom::dist(t.pos, ball);
    if (d < best_d - 0.01 || (std::fabs(d - best_d) < 0.01 && t.unum < best)) {
      best_d = d;
      best = t.unum;
    }
  }
  return best;
}

bool WorldModel::ball_kickable() const {
  if (!ball_.known() || ball_.age > 3 || kick_failed_) return false;
  const auto& type = game_.self_type();
  return geom::dist(ball_.pos, self_.pos) < type.kickable_area(game_.server()) - 0.05;
}

}  // namespace parallax::world
