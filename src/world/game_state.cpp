#include "world/game_state.h"

#include <cstdlib>

namespace parallax::world {

const rcss::PlayerType& GameState::player_type(int id) const {
  const auto it = types_.find(id);
  return it == types_.end() ? default_type_ : it->second;
}

void GameState::on_referee(const std::string& word) {
  // goal_l_N / goal_r_N carry the scorer's new score; they are the only mode not broadcast as is.
  if (word.rfind("goal_", 0) == 0 && word.size() > 7 && (word[5] == 'l' || word[5] == 'r') &&
      word[6] == '_') {
    const rcss::Side scorer = word[5] == 'l' ? rcss::Side::kLeft : rcss::Side::kRight;
    const int score = std::atoi(word.c_str() + 7);
    (scorer == side_ ? our_score_ : their_score_) = score;
    play_mode_ = rcss::PlayMode{rcss::PlayModeKind::kGoal, scorer};
    return;
  }
  if (auto mode = rcss::parse_play_mode(word)) play_mode_ = *mode;
  // Other words (half_time, time_up, cards, goalie_catch_ball_x, ...) are followed by the mode.
}

bool GameState::on_message(const rcss::Message& msg) {
  const rcss::PlayMode before = play_mode_;
  if (auto* m = std::get_if<rcss::InitMsg>(&msg)) {
    side_ = m->side;
    unum_ = m->unum;
    play_mode_ = m->play_mode;
  } else if (auto* c = std::get_if<rcss::CoachInitMsg>(&msg)) {
    side_ = c->side;
    coach_ = true;
  } else if (auto* r = std::get_if<rcss::ReconnectMsg>(&msg)) {
    side_ = r->side;
    play_mode_ = r->play_mode;
  } else if (auto* sp = std::get_if<rcss::ServerParamMsg>(&msg)) {
    server_ = sp->params;
    default_type_ = rcss::default_player_type(server_);
  } else if (auto* pp = std::get_if<rcss::PlayerParamMsg>(&msg)) {
    player_params_ = pp->params;
  } else if (auto* pt = std::get_if<rcss::PlayerTypeMsg>(&msg)) {
    types_[pt->type.id] = pt->type;
  } else if (auto* ch = std::get_if<rcss::ChangePlayerTypeMsg>(&msg)) {
    if (valid(ch->unum)) {
      if (ch->goalie) {
        if (ch->side == side_ && ch->unum == unum_) goalie_ = true;
      } else if (ch->type) {
        our_types_[ch->unum] = *ch->type;
      } else {
        their_types_[ch->unum] = -1;  // an opponent was substituted; its new type is unknown
      }
    }
  } else if (auto* sb = std::get_if<rcss::SenseBodyMsg>(&msg)) {
    time_ = sb->time;
    ++cycles_sensed_;
  } else if (auto* h = std::get_if<rcss::HearMsg>(&msg)) {
    if (h->sender == rcss::HearSender::kReferee) on_referee(h->text);
  } else if (auto* s = std::get_if<rcss::ScoreMsg>(&msg)) {
    our_score_ = s->ours;
    their_score_ = s->theirs;
  }
  // A fullstate (server::fullstate_l/r) is the truth, for measurement only (world/reference.h):
  // nothing of it reaches what the decisions read.
  return play_mode_ != before;
}

}  // namespace parallax::world
