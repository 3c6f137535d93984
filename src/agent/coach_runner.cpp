#include "agent/coach_runner.h"

#include <iostream>

#include "agent/message_recorder.h"
#include "coach/coach_decision.h"
#include "rcss/commands.h"
#include "rcss/parser.h"
#include "world/game_state.h"

namespace parallax::agent {

int run_coach(const CoachOptions& opts) {
  std::string error;
  auto formations = tactics::FormationSet::load_or_builtin(opts.formation_dir, error);
  if (!formations) {
    std::cerr << "error: formation " << error << "\n";
    return 2;
  }
  coach::CoachDecision decision(std::move(*formations));
  ServerSession session(opts.session, rcss::cmd::init_coach(opts.team, opts.version).text);
  MessageRecorder recorder(opts.record_dir, opts.team);
  world::GameState game(opts.team);
  long unparsed = 0;
  const int code = session.run([&](std::string_view text) {
    recorder.record(text);
    const rcss::ParseResult r = rcss::parse_message(text, rcss::Receiver::kCoach);
    if (!r.message) {
      ++unparsed;
      std::cerr << "warning: coach: skipped message: " << r.warning << "\n";
      return;
    }
    if (auto* err = std::get_if<rcss::ErrorMsg>(&*r.message)) {
      if (!session.connected()) {
        session.finish(1, opts.team + " coach: the server refused init: (error " + err->text + ")",
                       false);
        return;
      }
      std::cerr << "warning: coach: server said (error " << err->text << ")\n";
    }
    game.on_message(*r.message);
    for (const auto& c : decision.on_message(*r.message, game)) session.send(c.text);
    for (const auto& e : decision.take_events()) std::cerr << "coach " << e << "\n";
    if (std::holds_alternative<rcss::CoachInitMsg>(*r.message)) {
      session.mark_connected();
      recorder.open("coach");
      // With the eye on, the server sends see_global every cycle (so silence means it is gone)
      // and, in synch mode, waits for our (done).
      session.send(rcss::cmd::eye(true).text);
    } else if (std::holds_alternative<rcss::ThinkMsg>(*r.message)) {
      session.send(rcss::cmd::done().text);
    }
  });
  recorder.flush();
  std::cerr << "stats " << opts.team << "-coach: unparsed messages " << unparsed << ", type changes sent "
            << decision.changes_sent() << ", refused " << decision.changes_refused() << "\n";
  return code;
}

}  // namespace parallax::agent
