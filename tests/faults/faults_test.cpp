// Faults on the wire, end to end with the real parallax_player / parallax_coach binaries over
// loopback: the server dying mid-match (every process exits within 3 s, saying why), a proxy that
// drops, duplicates and reorders datagrams both ways (the player keeps deciding), datagrams from
// foreign addresses (ignored), and a restarted player coming back with (reconnect) when the play
// mode allows it. A stand-in server is used always; the real rcssserver too when it is found
// ($RCSSSERVER or PATH), otherwise those cases skip saying so.
#include <gtest/gtest.h>

#include <regex>

#include "faults/fault_support.h"

namespace parallax::faults {
namespace {

class Faults : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kPlayer) || !std::filesystem::exists(kCoach))
      GTEST_SKIP() << "parallax_player / parallax_coach not built";
  }
  std::vector<std::string> player_args(unsigned short port, std::vector<std::string> extra = {}) {
    std::vector<std::string> a{kPlayer, "--host", "127.0.0.1", "--port", std::to_string(port),
                               "--team", "FaultT"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
};

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// --- the server dies --------------------------------------------------------------------------

TEST_F(Faults, PlayerExitsWithin3sOfTheServerPortClosing) {
  StandInServer server;
  LoggedChild player(player_args(server.port()), temp_path("player.log"));
  ASSERT_NE(server.accept(5000ms, "(init l 2 play_on)"), "");
  int done = 0;
  for (int i = 0; i < 20; ++i) done += server.cycle().done;
  EXPECT_GE(done, 18);  // it was playing
  server.close();
  const auto t0 = Clock::now();
  const int code = player.wait_for(4000ms);
  const double took = seconds_since(t0);
  EXPECT_EQ(code, 0) << player.output();
  EXPECT_LT(took, 3.0) << player.output();
  EXPECT_NE(player.output().find("server lost"), std::string::npos) << player.output();
  EXPECT_NE(player.output().find("stats FaultT-2: cycles 20"), std::string::npos) << player.output();
}

TEST_F(Faults, PlayerExitsWithin3sWhenTheServerFallsSilentWithItsPortOpen) {
  // A hung server (or a host gone from the network) sends no ICMP: silence alone must do.
  StandInServer server;
  LoggedChild player(player_args(server.port()), temp_path("player.log"));
  ASSERT_NE(server.accept(5000ms, "(init l 2 play_on)"), "");
  for (int i = 0; i < 10; ++i) server.cycle();
  const auto t0 = Clock::now();
  // The player probes the silent server before giving up, and the probe is harmless: (done).
  int probes = 0;
  for (const auto& d : server.listen(2000ms)) probes += d == "(done)";
  const int code = player.wait_for(4000ms);
  const double took = seconds_since(t0);
  EXPECT_EQ(code, 0) << player.output();
  EXPECT_LT(took, 3.0) << player.output();
  EXPECT_GE(probes, 1);
  EXPECT_NE(player.output().find("no message from the server"), std::string::npos) << player.output();
}

TEST_F(Faults, CoachExitsWithin3sOfTheServerPortClosing) {
  StandInServer server;
  LoggedChild coach({kCoach, "--host", "127.0.0.1", "--port", std::to_string(server.port()),
                     "--team", "FaultT"},
                    temp_path("coach.log"));
  ASSERT_NE(server.accept(5000ms, "(init l ok)"), "");
  for (int i = 0; i < 5; ++i) server.send("(see_global 0 ((b) 0 0 0 0))");
  std::this_thread::sleep_for(100ms);
  server.close();
  const auto t0 = Clock::now();
  EXPECT_EQ(coach.wait_for(4000ms), 0) << coach.output();
  EXPECT_LT(seconds_since(t0), 3.0) << coach.output();
  EXPECT_NE(coach.output().find("exiting"), std::string::npos) << coach.output();
}

// --- a lossy, duplicating, reordering network -------------------------------------------------

TEST_F(Faults, PlayerKeepsDecidingThroughALossyProxy) {
  StandInServer server;
  UdpProxy proxy(loopback(server.port()), {0.10, 0.10, 0.10}, 7);
  LoggedChild player(player_args(proxy.port()), temp_path("player.log"));
  // Init and its answer cross the proxy too: the player retries init every second.
  std::string init;
  for (int i = 0; i < 6 && init.empty(); ++i) init = server.accept(1000ms, "(init l 3 play_on)");
  ASSERT_NE(init, "") << player.output();
  int done = 0, body = 0, body_late = 0;
  const int kCycles = 150;
  for (int i = 0; i < kCycles; ++i) {
    const auto c = server.cycle(60ms);
    done += c.done;
    body += c.body;
    if (i >= kCycles - 30) body_late += c.body;
  }
  ASSERT_TRUE(player.running()) << player.output();
  // 10 % lost each way: about 81 % of cycles see both the think and the done; decisions go on to
  // the end and the process never stops.
  EXPECT_GT(done, kCycles / 2) << player.output();
  EXPECT_GT(body, kCycles / 2) << player.output();
  EXPECT_GT(body_late, 10) << player.output();
  EXPECT_GT(proxy.dropped(), 10);
  EXPECT_GT(proxy.duplicated(), 10);
  EXPECT_GT(proxy.reordered(), 10);
  player.signal(SIGTERM);
  EXPECT_EQ(player.wait_for(3000ms), 0) << player.output();
  EXPECT_NE(player.output().find("stats FaultT-3:"), std::string::npos) << player.output();
}

// --- foreign datagrams -------------------------------------------------------------------------

TEST_F(Faults, DatagramsFromForeignAddressesAreIgnored) {
  StandInServer server;
  LoggedChild player(player_args(server.port()), temp_path("player.log"));
  ASSERT_NE(server.accept(5000ms, "(init l 4 play_on)"), "");
  server.cycle();
  asio::io_context io;
  // Another host (127.0.0.2 is loopback too) and another port of the server's own host.
  udp::socket other_host(io), other_port(io);
  other_host.open(udp::v4());
  other_host.bind(udp::endpoint(asio::ip::make_address("127.0.0.2"), 0));
  other_port.open(udp::v4());
  other_port.bind(loopback());
  const udp::endpoint target = server.client_endpoint();
  int done = 0, extra_dones = 0;
  for (int i = 0; i < 40; ++i) {
    for (udp::socket* s : {&other_host, &other_port}) {
      // If any of these were believed: extra decisions and (done)s, a refused init, a new side.
      send_text(*s, target, "(think)");
      send_text(*s, target, kSenseBody);
      send_text(*s, target, "(error no_more_team_or_player_or_goalie)");
      send_text(*s, target, "(init r 9 play_on)");
      send_text(*s, target, "(see 1 ((b) 1");
    }
    const auto c = server.cycle();
    done += c.done;
    extra_dones += std::max(0, c.dones - 1);
  }
  EXPECT_GE(done, 38) << player.output();
  EXPECT_EQ(extra_dones, 0) << player.output();
  EXPECT_TRUE(player.running()) << player.output();
  // Nothing is ever sent to the strangers.
  EXPECT_TRUE(drain(other_host, 50ms).empty());
  EXPECT_TRUE(drain(other_port, 50ms).empty());
  player.signal(SIGTERM);
  EXPECT_EQ(player.wait_for(3000ms), 0);
  EXPECT_NE(player.output().find("stats FaultT-4: cycles 41"), std::string::npos) << player.output();
}

// --- a restarted player reconnects -------------------------------------------------------------

TEST_F(Faults, RestartedPlayerReconnectsOutsidePlayOn) {
  StandInServer server;
  {
    LoggedChild first(player_args(server.port()), temp_path("player1.log"));
    ASSERT_NE(server.accept(5000ms, "(init l 5 before_kick_off)"), "");
    for (int i = 0; i < 5; ++i) server.cycle();
    first.kill_now();  // the process crashes
  }
  StandInServer::Cycle c;
  LoggedChild second(player_args(server.port(), {"--reconnect", "5"}), temp_path("player2.log"));
  const std::string request = server.accept(5000ms, "(reconnect l free_kick_l)");
  EXPECT_EQ(request, "(reconnect FaultT 5)");
  int done = 0, body = 0;
  server.send("(hear 0 referee play_on)");
  for (int i = 0; i < 20; ++i) {
    c = server.cycle();
    done += c.done;
    body += c.body;
  }
  EXPECT_GE(done, 19) << second.output();
  EXPECT_GE(body, 15) << second.output();
  second.signal(SIGTERM);
  EXPECT_EQ(second.wait_for(3000ms), 0);
  // (The reconnect reply carries no number: the process reports the unum it knows.)
  EXPECT_TRUE(std::regex_search(second.output(), std::regex("stats FaultT-[0-9]+: cycles 20,")))
      << second.output();
}

TEST_F(Faults, ReconnectRefusedInPlayOnEndsTheProcessWithTheReason) {
  StandInServer server;
  LoggedChild player(player_args(server.port(), {"--reconnect", "5"}), temp_path("player.log"));
  ASSERT_EQ(server.accept(5000ms, "(error cannot_reconnect_while_playon)"), "(reconnect FaultT 5)");
  EXPECT_EQ(player.wait_for(3000ms), 1) << player.output();
  EXPECT_NE(player.output().find("cannot_reconnect_while_playon"), std::string::npos)
      << player.output();
}

// --- the same against the real rcssserver ------------------------------------------------------

class RealServerFaults : public Faults {
 protected:
  void SetUp() override {
    Faults::SetUp();
    if (IsSkipped()) return;
    server_bin_ = find_rcssserver();
    if (server_bin_.empty()) GTEST_SKIP() << "no rcssserver ($RCSSSERVER or PATH): real-server case skipped";
    port_ = free_port_triple();
    if (port_ == 0) GTEST_SKIP() << "no free UDP ports at or above 20000";
  }
  std::string server_bin_;
  unsigned short port_ = 0;
};

void expect_exit_after_server_kill(Faults* self_unused, const std::string& bin, unsigned short port,
                                   bool synch) {
  (void)self_unused;
  RealServer server(bin, synch, port);
  std::vector<std::unique_ptr<LoggedChild>> clients;
  for (int i = 0; i < 2; ++i) {
    clients.push_back(std::make_unique<LoggedChild>(
        std::vector<std::string>{kPlayer, "--host", "127.0.0.1", "--port", std::to_string(port),
                                 "--team", "RealT", "--verbose"},
        temp_path("real-player.log")));
    ASSERT_TRUE(clients.back()->wait_output("connected", 8000ms)) << clients.back()->output();
  }
  clients.push_back(std::make_unique<LoggedChild>(
      std::vector<std::string>{kCoach, "--host", "127.0.0.1", "--port", std::to_string(port + 2),
                               "--team", "RealT"},
      temp_path("real-coach.log")));
  std::this_thread::sleep_for(1500ms);
  for (auto& c : clients) ASSERT_TRUE(c->running()) << c->output();
  server.process().kill_now();
  const auto t0 = Clock::now();
  for (auto& c : clients) {
    const int code = c->wait_for(4000ms);
    EXPECT_EQ(code, 0) << c->output();
  }
  EXPECT_LT(seconds_since(t0), 3.0);
  for (auto& c : clients) EXPECT_NE(c->output().find("exiting"), std::string::npos) << c->output();
}

TEST_F(RealServerFaults, EveryProcessExitsWithin3sOfASynchServerKill) {
  expect_exit_after_server_kill(this, server_bin_, port_, true);
}

TEST_F(RealServerFaults, EveryProcessExitsWithin3sOfARealTimeServerKill) {
  expect_exit_after_server_kill(this, server_bin_, port_, false);
}

TEST_F(RealServerFaults, PlayerKeepsPlayingThroughALossyProxy) {
  RealServer server(server_bin_, true, port_);
  std::this_thread::sleep_for(500ms);
  UdpProxy proxy(loopback(port_), {0.05, 0.05, 0.05}, 11);
  LoggedChild player(player_args(proxy.port(), {"--verbose"}), temp_path("player.log"));
  ASSERT_TRUE(player.wait_output("connected", 8000ms)) << player.output();
  const long before = proxy.forwarded();
  std::this_thread::sleep_for(3000ms);
  EXPECT_TRUE(player.running()) << player.output();
  // Synch mode: a (done) every cycle, both ways through the proxy.
  EXPECT_GT(proxy.forwarded() - before, 40);
  EXPECT_GT(proxy.dropped(), 0);
  player.signal(SIGTERM);
  EXPECT_EQ(player.wait_for(3000ms), 0) << player.output();
  EXPECT_NE(player.output().find("stats FaultT-1: cycles"), std::string::npos) << player.output();
}

TEST_F(RealServerFaults, RestartedPlayerReconnects) {
  RealServer server(server_bin_, false, port_);
  {
    LoggedChild first(player_args(port_, {"--verbose"}), temp_path("player1.log"));
    ASSERT_TRUE(first.wait_output("connected", 8000ms)) << first.output();
    first.kill_now();
  }
  // The server frees the slot once a datagram to the dead client bounces (next cycle).
  std::this_thread::sleep_for(500ms);
  LoggedChild second(player_args(port_, {"--reconnect", "1", "--verbose"}), temp_path("player2.log"));
  ASSERT_TRUE(second.wait_output("connected", 8000ms)) << second.output();
  std::this_thread::sleep_for(500ms);
  EXPECT_TRUE(second.running()) << second.output();
  EXPECT_EQ(second.output().find("refused"), std::string::npos) << second.output();
  second.signal(SIGTERM);
  EXPECT_EQ(second.wait_for(3000ms), 0) << second.output();
}

}  // namespace
}  // namespace parallax::faults
