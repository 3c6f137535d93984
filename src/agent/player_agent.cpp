#include "agent/player_agent.h"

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
}

std::vector<rcss::Command> PlayerAgent::decide() {
  auto cmds = keep_one_body_command(decision_.decide(world_));
  world_.on_commands_sent(cmds);
  return cmds;
}

}  // namespace parallax::agent
