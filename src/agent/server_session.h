// One client's connection lifetime, shared by the player and the coach: the init handshake
// (resent until answered), the silence watchdog, SIGINT/SIGTERM (bye, then exit) and a lost
// server. Everything runs on one Boost.Asio io_context thread.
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

 private:
  void arm_watchdog();
  void arm_init_retry();

  SessionConfig cfg_;
  std::string init_command_;
  boost::asio::io_context io_;
  net::UdpClient udp_;
  boost::asio::steady_timer watchdog_, init_retry_;
  boost::asio::signal_set signals_;
  std::chrono::steady_clock::time_point last_message_;
  bool connected_ = false;
  bool finished_ = false;
  int exit_code_ = 0;
};

}  // namespace parallax::agent
