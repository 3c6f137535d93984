// The simulator's parameter sets as plain values: server_param, player_param and player_type.
// Defaults are rcssserver 19's, so code can run before (or without) the server's messages.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace parallax::rcss {

struct SExp;

struct ServerParams {
  // physics
  double ball_size = 0.085, ball_decay = 0.94, ball_rand = 0.05, ball_speed_max = 3.0;
  double ball_accel_max = 2.7, ball_weight = 0.2;
  double player_size = 0.3, player_decay = 0.4, player_rand = 0.1, player_weight = 60.0;
  double player_speed_max = 1.05, player_speed_max_min = 0.75, player_accel_max = 1.0;
  double stamina_max = 8000.0, stamina_inc_max = 45.0, stamina_capacity = 130600.0;
  double recover_dec_thr = 0.3, recover_dec = 0.002, recover_min = 0.5, recover_init = 1.0;
  double effort_dec_thr = 0.3, effort_dec = 0.005, effort_inc_thr = 0.6, effort_inc = 0.01;
  double effort_init = 1.0, effort_min = 0.6, extra_stamina = 50.0;
  double dash_power_rate = 0.006, kick_power_rate = 0.027, kickable_margin = 0.7;
  double kick_rand = 0.1, inertia_moment = 5.0;
  double max_dash_power = 100.0, min_dash_power = 0.0, max_dash_angle = 180.0;
  double min_dash_angle = -180.0, dash_angle_step = 1.0;
  double side_dash_rate = 0.4, back_dash_rate = 0.7;
  double maxpower = 100.0, minpower = -100.0, maxmoment = 180.0, minmoment = -180.0;
  double maxneckmoment = 180.0, minneckmoment = -180.0, maxneckang = 90.0, minneckang = -90.0;
  double catchable_area_l = 1.2, catchable_area_w = 1.0, catch_probability = 1.0;
  double max_catch_angle = 90.0, min_catch_angle = -90.0;
  int catch_ban_cycle = 5, goalie_max_moves = 2;
  double tackle_dist = 2.0, tackle_back_dist = 0.0, tackle_width = 1.25, tackle_exponent = 6.0;
  double tackle_power_rate = 0.027, max_tackle_power = 100.0, max_back_tackle_power = 0.0;
  double foul_exponent = 10.0, tackle_rand_factor = 2.0;
  int tackle_cycles = 10, foul_cycles = 5;
  double wind_force = 0.0, wind_dir = 0.0, wind_rand = 0.0;
  // vision and hearing
  double visible_angle = 90.0, visible_distance = 3.0;
  double quantize_step = 0.1, quantize_step_l = 0.01;
  double audio_cut_dist = 50.0;
  int say_msg_size = 10, hear_max = 1, hear_inc = 1, hear_decay = 1;
  // field and rules
  double goal_width = 14.02, ckick_margin = 1.0, offside_active_area_size = 2.5;
  double offside_kick_margin = 9.15, control_radius = 2.0, ball_stuck_area = 3.0;
  int drop_ball_time = 100, point_to_ban = 5, point_to_duration = 20;
  bool use_offside = true, forbid_kick_off_offside = true, back_passes = true;
  bool free_kick_faults = true;
  // timing
  int simulator_step = 100, sense_body_step = 100, send_step = 150, synch_see_offset = 0;
  int half_time = 300, extra_half_time = 100, nr_normal_halfs = 2, nr_extra_halfs = 2;
  bool synch_mode = false, penalty_shoot_outs = true;
  // v18 observation ranges of the focus point
  double max_focus_dist = 40.0;
  // v19 gaussian_see noise rates: every player type copies these (rcssserver heteroplayer.cpp,
  // HeteroPlayer::setDefaultGaussianObservationParams) and prints them in its player_type.
  double dist_noise_rate = 0.0125, focus_dist_noise_rate = 0.0125;
  double land_dist_noise_rate = 0.00125, land_focus_dist_noise_rate = 0.00125;
  // every parameter as the server printed it, including those not typed above
  std::map<std::string, std::string> raw;

  // Half length in cycles (half_time is sent in seconds).
  int half_time_cycles() const { return half_time * 1000 / simulator_step; }
};

struct PlayerParams {
  int player_types = 18, subs_max = 3, pt_max = 1;
  bool allow_mult_default_type = false;
  int random_seed = -1;
  std::map<std::string, std::string> raw;
};

struct PlayerType {
  int id = 0;
  double player_speed_max = 1.05, stamina_inc_max = 45.0, player_decay = 0.4;
  double inertia_moment = 5.0, dash_power_rate = 0.006, player_size = 0.3;
  double kickable_margin = 0.7, kick_rand = 0.1, extra_stamina = 50.0;
  double effort_max = 1.0, effort_min = 0.6, kick_power_rate = 0.027;
  double foul_detect_probability = 0.5, catchable_area_l_stretch = 1.0;
  // v18 observation lengths
  double unum_far_length = 20.0, unum_too_far_length = 40.0, team_far_length = 125.096;
  double team_too_far_length = 125.096, player_max_observation_length = 125.096;
  double ball_vel_far_length = 20.0, ball_vel_too_far_length = 40.0;
  double ball_max_observation_length = 125.096, flag_chg_far_length = 20.0;
  double flag_chg_too_far_length = 40.0, flag_max_observation_length = 125.096;
  // v19 gaussian-see noise rates (the observer's own type's are the ones his sees use)
  double dist_noise_rate = 0.0125, focus_dist_noise_rate = 0.0125;
  double land_dist_noise_rate = 0.00125, land_focus_dist_noise_rate = 0.00125;

  double kickable_area(const ServerParams& sp) const {
    return player_size + sp.ball_size + kickable_margin;
  }
  // The fastest steady speed this type reaches with full dashes, capped by player_speed_max.
  double real_speed_max(const ServerParams& sp) const;
};

// A player type built from the server defaults (what type 0 is).
PlayerType default_player_type(const ServerParams& sp);

// Fills `out` from a `(server_param ...)`-style list. Returns the names whose values could not be
// read (wrong type); unknown names are kept in `raw` only, since the server adds parameters.
std::vector<std::string> read_params(const SExp& msg, ServerParams& out);
std::vector<std::string> read_params(const SExp& msg, PlayerParams& out);
std::vector<std::string> read_params(const SExp& msg, PlayerType& out);

}  // namespace parallax::rcss
