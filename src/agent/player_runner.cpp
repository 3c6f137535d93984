#include "agent/player_runner.h"

#include <chrono>
#include <ctime>
#include <iostream>

#include "agent/message_recorder.h"
#include "agent/player_agent.h"
#include "agent/runtime_stats.h"
#include "rcss/parser.h"
#include "world/reference.h"

namespace parallax::agent {

std::vector<rcss::Command> after_connect_commands(const PlayerOptions& opts) {
  std::vector<rcss::Command> out;
  if (opts.gaussian_see) out.push_back(rcss::cmd::gaussian_see());
  return out;
}

namespace {

// --gaussian-see: a request the server has not confirmed after this many sense_bodies (the
// datagram was lost) is sent again, at most kGaussianSeeRetries times.
constexpr int kGaussianSeeRetryCycles = 10;
constexpr int kGaussianSeeRetries = 2;

class PlayerRunner {
 public:
  PlayerRunner(const PlayerOptions& opts, tactics::FormationSet formation)
      : opts_(opts),
        session_(opts.session, init_command(opts)),
        agent_(world::WorldModel(opts.team, world_config(opts)), std::move(formation), opts.say),
        clock_(opts.clock),
        timer_(session_.io()),
        recorder_(opts.record_dir, opts.team) {
    agent_.world().game().set_goalie(opts.goalie);
  }

  int run() {
    const int code = session_.run([this](std::string_view d) { on_datagram(d); });
    recorder_.flush();
    stats_.print(std::cerr, who());
    // The player types as this player learnt them from the server (change_player_type).
    const auto& g = agent_.world().game();
    std::cerr << "types " << who() << ":";
    for (int u = 1; u <= 11; ++u) std::cerr << " " << u << "=" << g.our_type_id(u);
    std::cerr << "\n";
    if (reference_.cycles() > 0) reference_.print(std::cerr, who());
    return code;
  }

 private:
  static world::WorldModelConfig world_config(const PlayerOptions& o) {
    world::WorldModelConfig c;
    c.estimator = o.estimator == "baseline" ? world::Estimator::kBaseline : world::Estimator::kDenoiser;
    return c;
  }

  static std::string init_command(const PlayerOptions& o) {
    if (o.reconnect_unum > 0) return rcss::cmd::reconnect(o.team, o.reconnect_unum).text;
    return rcss::cmd::init_player(o.team, o.version, o.goalie).text;
  }

  std::string who() const {
    return opts_.team + "-" + std::to_string(agent_.world().game().unum());
  }

  void on_datagram(std::string_view text) {
    recorder_.record(text);
    const rcss::ParseResult r = rcss::parse_message(text);
    if (!r.message) {
      stats_.on_parse_failure();
      std::cerr << "warning: " << who() << ": skipped message: " << r.warning << "\n";
      return;
    }
    const rcss::Message& msg = *r.message;
    if (auto* err = std::get_if<rcss::ErrorMsg>(&msg)) {
      if (!session_.connected()) {  // init refused: nothing more to do
        session_.finish(1, opts_.team + ": the server refused init: (error " + err->text + ")",
                        false);
        return;
      }
      stats_.on_server_error();
      std::cerr << "warning: " << who() << ": server said (error " << err->text << ")\n";
    }
    if (std::holds_alternative<rcss::InitMsg>(msg) || std::holds_alternative<rcss::ReconnectMsg>(msg)) {
      session_.mark_connected();
    }
    agent_.on_message(msg);
    if (std::holds_alternative<rcss::ReconnectMsg>(msg))
      agent_.world().game().set_unum(opts_.reconnect_unum);
    if (std::holds_alternative<rcss::InitMsg>(msg) || std::holds_alternative<rcss::ReconnectMsg>(msg)) {
      recorder_.open(std::to_string(agent_.world().game().unum()));
      if (opts_.verbose) std::cerr << who() << ": connected\n";
      for (const auto& c : after_connect_commands(opts_)) session_.send(c.text);
      gaussian_wait_ = 0;
      gaussian_retries_ = 0;
    }
    if (opts_.gaussian_see && std::holds_alternative<rcss::SenseBodyMsg>(msg) && !agent_.world().gaussian_see() &&
        gaussian_retries_ < kGaussianSeeRetries && ++gaussian_wait_ >= kGaussianSeeRetryCycles) {
      session_.send(rcss::cmd::gaussian_see().text);
      gaussian_wait_ = 0;
      ++gaussian_retries_;
    }
    if (auto* sp = std::get_if<rcss::ServerParamMsg>(&msg)) clock_.set_synch_mode(sp->params.synch_mode);
    if (auto* fs = std::get_if<rcss::FullStateMsg>(&msg)) truth_ = *fs;  // measurement only
    if (std::holds_alternative<rcss::SenseBodyMsg>(msg)) {
      stats_.on_cycle();
      act(clock_.on_sense_body(agent_.see_interval()));
    } else if (std::holds_alternative<rcss::SeeMsg>(msg)) {
      act(clock_.on_see());
    } else if (std::holds_alternative<rcss::ThinkMsg>(msg)) {
      act(clock_.on_think());
      session_.send(rcss::cmd::done().text);
    }
  }

  void act(DecisionClock::Action a) {
    if (a == DecisionClock::Action::kDecide) {
      timer_.cancel();
      decide_and_send();
    } else if (a == DecisionClock::Action::kArmTimer) {
      timer_.expires_after(std::chrono::milliseconds(clock_.timer_ms()));
      timer_.async_wait([this](const boost::system::error_code& ec) {
        if (!ec) act(clock_.on_timer());
      });
    }
  }

  static double process_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
  }

  void decide_and_send() {
    clock_.mark_decided();
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = process_cpu_ms();
    const bool on_ball = agent_.world().ball_kickable();
    const auto cmds = agent_.decide();
    for (const auto& e : agent_.take_events()) std::cerr << "event " << who() << " " << e << "\n";
    // Reference mode: the world model as it decided, against the truth of this cycle.
    const auto& w = agent_.world();
    if (truth_ && truth_->time == w.game().time() && w.game().play_mode().kind == rcss::PlayModeKind::kPlayOn) {
      const auto e = world::compare_to_fullstate(w, *truth_);
      reference_.add(e);
      std::cerr << world::reference_line(e) << "\n";
      truth_.reset();
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    bool body = false;
    for (const auto& c : cmds) body = body || c.is_body();
    stats_.on_decision(ms, body, agent_.world().game().play_mode().kind == rcss::PlayModeKind::kPlayOn,
                       process_cpu_ms() - cpu_start, on_ball);
    if (!clock_.synch_mode()) recorder_.record("(think)");  // where we decided, as librcsc logs
    if (!cmds.empty()) session_.send(rcss::join_commands(cmds));
  }

  PlayerOptions opts_;
  std::optional<rcss::FullStateMsg> truth_;  // the last fullstate (reference mode)
  world::ReferenceSummary reference_;
  ServerSession session_;
  PlayerAgent agent_;
  DecisionClock clock_;
  boost::asio::steady_timer timer_;
  MessageRecorder recorder_;
  RuntimeStats stats_;
  int gaussian_wait_ = 0, gaussian_retries_ = 0;  // --gaussian-see not yet confirmed
};

}  // namespace

int run_player(const PlayerOptions& opts) {
  std::string error;
  auto formations = tactics::FormationSet::load_or_builtin(opts.formation_dir, error);
  if (!formations) {
    std::cerr << "error: formation " << error << "\n";
    return 2;
  }
  PlayerRunner runner(opts, std::move(*formations));
  return runner.run();
}

}  // namespace parallax::agent
