// One client's connection lifetime, shared by the player and the coach: the init handshake
// (resent until answered), the silence watchdog, SIGINT/SIGTERM (bye, then exit) and a lost
// server. Everything runs on one Boost.Asio io_context thread.
//
// A dead server sends nothing, and a client that only answers what it receives then sends nothing
// either, so the operating system never gets to say the port is closed. Once connected, after
// probe_after_s of silence the session sends a harmless (done) every half second: a live server
// ignores it (synch mode waits at most 1.25 s for a slow client, so a live server is never that
// quiet), a dead one answers with ICMP port unreachable and the session ends at once. The kernel
// rate-limits ICMP per destination (a burst of about 6, then about one a second), and 24 clients
// share 127.0.0.1, so some probes go unanswered: once connected, lost_after_s of silence also ends
// the session (a live server in either mode sends every cycle, and its longest legitimate pause,
// the synch-mode wait for a late client, is 1.25 s). Before the init is answered,
// server_timeout_s applies.
// An exception thrown while handling one message is logged, counted and the loop goes on.
#pragma once

#include <boost/asio.hpp>
#include <chrono>
#include <functional>
#include <string>

#include "net/udp_client.h"

namespace parallax::agent {

struct SessionConfig {
  std::string host = "127.0.0.1";
  int port = 6000;
  double server_timeout_s = 5.0;  // no message for this long ends the process
  double probe_after_s = 1.0;     // silence before probing whether the server is still there
  double lost_after_s = 2.5;      // once connected: silence that means the server is gone
  std::string who = "player";     // for log lines
};

class ServerSession {
 public:
  using DatagramHandler = std::function<void(std::string_view)>;

  ServerSession(SessionConfig cfg, std::string init_command);

  // Runs until the session ends; returns the process exit code.
  int run(DatagramHandler on_datagram);
  void send(const std::string& text) { udp_.send(text); }
  // The init was answered: stop resending it.
  void mark_connected() { connected_ = true; }
  bool connected() const { return connected_; }
  // Ends the session: prints `why`, sends (bye) when asked, stops the loop.
  void finish(int exit_code, const std::string& why, bool send_bye);
  boost::asio::io_context& io() { return io_; }
  const SessionConfig& config() const { return cfg_; }
  long probes_sent() const { return probes_; }
  long handler_exceptions() const { return exceptions_; }
  long foreign_datagrams() const { return udp_.foreign_datagrams(); }

 private:
  void arm_watchdog();
  void arm_init_retry();

  SessionConfig cfg_;
  std::string init_command_;
  boost::asio::io_context io_;
  net::UdpClient udp_;
  boost::asio::steady_timer watchdog_, init_retry_;
  boost::asio::signal_set signals_;
  std::chrono::steady_clock::time_point last_message_, last_probe_;
  long probes_ = 0, exceptions_ = 0;
  bool connected_ = false;
  bool finished_ = false;
  int exit_code_ = 0;
};

}  // namespace parallax::agent
