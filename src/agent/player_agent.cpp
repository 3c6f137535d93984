#include "agent/player_agent.h"

#include "comm/hearing.h"
#include "comm/say_policy.h"

namespace parallax::agent {

std::vector<rcss::Command> keep_one_body_command(std::vector<rcss::Command> cmds) {
  std::vector<rcss::Command> out;
  bool body = false, neck = false;
  for (auto& c : cmds) {
    if (c.is_body()) {
      if (body) continue;
      body = true;
    }
    if (c.kind == rcss::CommandKind::kTurnNeck) {
      if (neck) continue;  // the server ignores a second turn_neck too
      neck = true;
    }
    out.push_back(std::move(c));
  }
  return out;
}

void PlayerAgent::on_message(const rcss::Message& msg) {
  if (auto* sb = std::get_if<rcss::SenseBodyMsg>(&msg)) {
    switch (sb->view_width) {
      case rcss::ViewWidth::kNarrow: see_interval_ = 1; break;
      case rcss::ViewWidth::kNormal: see_interval_ = 2; break;
      case rcss::ViewWidth::kWide: see_interval_ = 3; break;
    }
  }
  world_.on_message(msg);
  if (communicate_)
    if (auto* h = std::get_if<rcss::HearMsg>(&msg)) comm::apply_heard(*h, world_);
}

std::vector<rcss::Command> PlayerAgent::decide() {
  auto cmds = keep_one_body_command(decision_.decide(world_));
  world_.on_commands_sent(cmds);
  if (communicate_) {
    // After the body and neck: what the world model now expects the ball to do includes our
    // kick. The attention changes only when its target does; the say goes last.
    const int target = comm::attention_target(world_);
    if (target != attention_) {
      cmds.push_back(target > 0 ? rcss::cmd::attentionto(rcss::cmd::AttentionTeam::kOur, target)
                                : rcss::cmd::attentionto_off());
      attention_ = target;
    }
    if (const auto text = comm::choose_say(world_, decision_.pass_receiver()))
      if (auto say = rcss::cmd::say(*text, static_cast<std::size_t>(world_.game().server().say_msg_size)))
        cmds.push_back(*say);
  }
  return cmds;
}

}  // namespace parallax::agent
