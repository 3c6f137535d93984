#include "rcss/params.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "rcss/sexp.h"

namespace parallax::rcss {

namespace {

template <typename T>
using Field = std::variant<double T::*, int T::*, bool T::*>;

template <typename T>
using FieldTable = std::map<std::string, Field<T>>;

const FieldTable<ServerParams>& server_fields() {
  using S = ServerParams;
  static const FieldTable<S> table = {
      {"ball_size", &S::ball_size}, {"ball_decay", &S::ball_decay}, {"ball_rand", &S::ball_rand},
      {"ball_speed_max", &S::ball_speed_max}, {"ball_accel_max", &S::ball_accel_max},
      {"ball_weight", &S::ball_weight}, {"player_size", &S::player_size},
      {"player_decay", &S::player_decay}, {"player_rand", &S::player_rand},
      {"player_weight", &S::player_weight}, {"player_speed_max", &S::player_speed_max},
      {"player_speed_max_min", &S::player_speed_max_min},
      {"player_accel_max", &S::player_accel_max}, {"stamina_max", &S::stamina_max},
      {"stamina_inc_max", &S::stamina_inc_max}, {"stamina_capacity", &S::stamina_capacity},
      {"recover_dec_thr", &S::recover_dec_thr}, {"recover_dec", &S::recover_dec},
      {"recover_min", &S::recover_min}, {"recover_init", &S::recover_init},
      {"effort_dec_thr", &S::effort_dec_thr}, {"effort_dec", &S::effort_dec},
      {"effort_inc_thr", &S::effort_inc_thr}, {"effort_inc", &S::effort_inc},
      {"effort_init", &S::effort_init}, {"effort_min", &S::effort_min},
      {"extra_stamina", &S::extra_stamina}, {"dash_power_rate", &S::dash_power_rate},
      {"kick_power_rate", &S::kick_power_rate}, {"kickable_margin", &S::kickable_margin},
      {"kick_rand", &S::kick_rand}, {"inertia_moment", &S::inertia_moment},
      {"max_dash_power", &S::max_dash_power}, {"min_dash_power", &S::min_dash_power},
      {"max_dash_angle", &S::max_dash_angle}, {"min_dash_angle", &S::min_dash_angle},
      {"dash_angle_step", &S::dash_angle_step}, {"side_dash_rate", &S::side_dash_rate},
      {"back_dash_rate", &S::back_dash_rate}, {"maxpower", &S::maxpower},
      {"minpower", &S::minpower}, {"maxmoment", &S::maxmoment}, {"minmoment", &S::minmoment},
      {"maxneckmoment", &S::maxneckmoment}, {"minneckmoment", &S::minneckmoment},
      {"maxneckang", &S::maxneckang}, {"minneckang", &S::minneckang},
      {"catchable_area_l", &S::catchable_area_l}, {"catchable_area_w", &S::catchable_area_w},
      {"catch_probability", &S::catch_probability}, {"max_catch_angle", &S::max_catch_angle},
      {"min_catch_angle", &S::min_catch_angle}, {"catch_ban_cycle", &S::catch_ban_cycle},
      {"goalie_max_moves", &S::goalie_max_moves}, {"tackle_dist", &S::tackle_dist},
      {"tackle_back_dist", &S::tackle_back_dist}, {"tackle_width", &S::tackle_width},
      {"tackle_exponent", &S::tackle_exponent}, {"tackle_power_rate", &S::tackle_power_rate},
      {"max_tackle_power", &S::max_tackle_power},
      {"max_back_tackle_power", &S::max_back_tackle_power}, {"foul_exponent", &S::foul_exponent},
      {"tackle_rand_factor", &S::tackle_rand_factor}, {"tackle_cycles", &S::tackle_cycles},
      {"foul_cycles", &S::foul_cycles}, {"wind_force", &S::wind_force},
      {"wind_dir", &S::wind_dir}, {"wind_rand", &S::wind_rand},
      {"visible_angle", &S::visible_angle}, {"visible_distance", &S::visible_distance},
      {"quantize_step", &S::quantize_step}, {"quantize_step_l", &S::quantize_step_l},
      {"audio_cut_dist", &S::audio_cut_dist}, {"say_msg_size", &S::say_msg_size},
      {"hear_max", &S::hear_max}, {"hear_inc", &S::hear_inc}, {"hear_decay", &S::hear_decay},
      {"goal_width", &S::goal_width}, {"ckick_margin", &S::ckick_margin},
      {"offside_active_area_size", &S::offside_active_area_size},
      {"offside_kick_margin", &S::offside_kick_margin}, {"control_radius", &S::control_radius},
      {"ball_stuck_area", &S::ball_stuck_area}, {"drop_ball_time", &S::drop_ball_time},
      {"point_to_ban", &S::point_to_ban}, {"point_to_duration", &S::point_to_duration},
      {"use_offside", &S::use_offside}, {"forbid_kick_off_offside", &S::forbid_kick_off_offside},
      {"back_passes", &S::back_passes}, {"free_kick_faults", &S::free_kick_faults},
      {"simulator_step", &S::simulator_step}, {"sense_body_step", &S::sense_body_step},
      {"send_step", &S::send_step}, {"synch_see_offset", &S::synch_see_offset},
      {"half_time", &S::half_time}, {"extra_half_time", &S::extra_half_time},
      {"nr_normal_halfs", &S::nr_normal_halfs}, {"nr_extra_halfs", &S::nr_extra_halfs},
      {"synch_mode", &S::synch_mode}, {"penalty_shoot_outs", &S::penalty_shoot_outs},
      {"max_focus_dist", &S::max_focus_dist},
      {"dist_noise_rate", &S::dist_noise_rate},
      {"focus_dist_noise_rate", &S::focus_dist_noise_rate},
      {"land_dist_noise_rate", &S::land_dist_noise_rate},
      {"land_focus_dist_noise_rate", &S::land_focus_dist_noise_rate},
  };
  return table;
}

const FieldTable<PlayerParams>& player_param_fields() {
  using P = PlayerParams;
  static const FieldTable<P> table = {
      {"player_types", &P::player_types}, {"subs_max", &P::subs_max}, {"pt_max", &P::pt_max},
      {"allow_mult_default_type", &P::allow_mult_default_type},
      {"random_seed", &P::random_seed},
  };
  return table;
}

const FieldTable<PlayerType>& player_type_fields() {
  using T = PlayerType;
  static const FieldTable<T> table = {
      {"id", &T::id}, {"player_speed_max", &T::player_speed_max},
      {"stamina_inc_max", &T::stamina_inc_max}, {"player_decay", &T::player_decay},
      {"inertia_moment", &T::inertia_moment}, {"dash_power_rate", &T::dash_power_rate},
      {"player_size", &T::player_size}, {"kickable_margin", &T::kickable_margin},
      {"kick_rand", &T::kick_rand}, {"extra_stamina", &T::extra_stamina},
      {"effort_max", &T::effort_max}, {"effort_min", &T::effort_min},
      {"kick_power_rate", &T::kick_power_rate},
      {"foul_detect_probability", &T::foul_detect_probability},
      {"catchable_area_l_stretch", &T::catchable_area_l_stretch},
      {"unum_far_length", &T::unum_far_length}, {"unum_too_far_length", &T::unum_too_far_length},
      {"team_far_length", &T::team_far_length}, {"team_too_far_length", &T::team_too_far_length},
      {"player_max_observation_length", &T::player_max_observation_length},
      {"ball_vel_far_length", &T::ball_vel_far_length},
      {"ball_vel_too_far_length", &T::ball_vel_too_far_length},
      {"ball_max_observation_length", &T::ball_max_observation_length},
      {"flag_chg_far_length", &T::flag_chg_far_length},
      {"flag_chg_too_far_length", &T::flag_chg_too_far_length},
      {"flag_max_observation_length", &T::flag_max_observation_length},
      {"dist_noise_rate", &T::dist_noise_rate},
      {"focus_dist_noise_rate", &T::focus_dist_noise_rate},
      {"land_dist_noise_rate", &T::land_dist_noise_rate},
      {"land_focus_dist_noise_rate", &T::land_focus_dist_noise_rate},
  };
  return table;
}

// Reads `(name value)` items into typed fields; returns the names with unreadable values.
template <typename T>
std::vector<std::string> read_into(const SExp& msg, const FieldTable<T>& table, T& out,
                                   std::map<std::string, std::string>* raw) {
  std::vector<std::string> bad;
  if (!msg.is_list()) return {"<not a list>"};
  for (std::size_t i = 1; i < msg.items.size(); ++i) {
    const SExp& item = msg.items[i];
    if (!item.is_list() || item.items.size() != 2 || !item.items[0].is_atom()) {
      bad.push_back("<item " + std::to_string(i) + ">");
      continue;
    }
    const std::string& name = item.items[0].text;
    const SExp& value = item.items[1];
    if (raw) (*raw)[name] = value.text;
    const auto it = table.find(name);
    if (it == table.end()) continue;
    const auto num = value.number();
    const bool is_int = std::holds_alternative<int T::*>(it->second);
    // An int parameter outside int's range is hostile input, not a value to cast (UB).
    if (!num || (is_int && !(std::fabs(*num) < 2.0e9))) {
      bad.push_back(name);
      continue;
    }
    std::visit(
        [&](auto member) {
          using M = std::remove_reference_t<decltype(out.*member)>;
          if constexpr (std::is_same_v<M, bool>) {
            out.*member = (*num != 0.0);
          } else if constexpr (std::is_same_v<M, int>) {
            out.*member = static_cast<int>(*num);
          } else {
            out.*member = *num;
          }
        },
        it->second);
  }
  return bad;
}

}  // namespace

double PlayerType::real_speed_max(const ServerParams& sp) const {
  const double terminal = sp.max_dash_power * dash_power_rate * effort_max / (1.0 - player_decay);
  return std::min(player_speed_max, terminal);
}

PlayerType default_player_type(const ServerParams& sp) {
  PlayerType t;
  t.player_speed_max = sp.player_speed_max;
  t.stamina_inc_max = sp.stamina_inc_max;
  t.player_decay = sp.player_decay;
  t.inertia_moment = sp.inertia_moment;
  t.dash_power_rate = sp.dash_power_rate;
  t.player_size = sp.player_size;
  t.kickable_margin = sp.kickable_margin;
  t.kick_rand = sp.kick_rand;
  t.extra_stamina = sp.extra_stamina;
  t.effort_max = sp.effort_init;
  t.effort_min = sp.effort_min;
  t.kick_power_rate = sp.kick_power_rate;
  t.dist_noise_rate = sp.dist_noise_rate;
  t.focus_dist_noise_rate = sp.focus_dist_noise_rate;
  t.land_dist_noise_rate = sp.land_dist_noise_rate;
  t.land_focus_dist_noise_rate = sp.land_focus_dist_noise_rate;
  return t;
}

std::vector<std::string> read_params(const SExp& msg, ServerParams& out) {
  return read_into(msg, server_fields(), out, &out.raw);
}
std::vector<std::string> read_params(const SExp& msg, PlayerParams& out) {
  return read_into(msg, player_param_fields(), out, &out.raw);
}
std::vector<std::string> read_params(const SExp& msg, PlayerType& out) {
  return read_into(msg, player_type_fields(), out, nullptr);
}

}  // namespace parallax::rcss
