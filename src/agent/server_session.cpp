#include "agent/server_session.h"

#include <algorithm>
#include <csignal>
#include <exception>
#include <iostream>

namespace parallax::agent {

using namespace std::chrono_literals;

ServerSession::ServerSession(SessionConfig cfg, std::string init_command)
    : cfg_(std::move(cfg)),
      init_command_(std::move(init_command)),
      udp_(io_, cfg_.host, cfg_.port),
      watchdog_(io_),
      init_retry_(io_),
      signals_(io_, SIGINT, SIGTERM) {}

int ServerSession::run(DatagramHandler on_datagram) {
  last_message_ = std::chrono::steady_clock::now();
  udp_.start(
      [this, on_datagram](std::string_view d) {
        last_message_ = std::chrono::steady_clock::now();
        on_datagram(d);
      },
      [this](const std::string& why) {
        finish(connected_ ? 0 : 1, cfg_.who + ": server lost (" + why + "); exiting", false);
      });
  signals_.async_wait([this](const boost::system::error_code& ec, int sig) {
    if (!ec) finish(0, cfg_.who + ": signal " + std::to_string(sig) + ", sending (bye)", true);
  });
  udp_.send(init_command_);
  arm_init_retry();
  arm_watchdog();
  // A handler that throws (a bug met by an unexpected message) must not end the match: Asio lets
  // run() be called again after an exception escapes a handler, and the other handlers stay armed.
  while (!finished_) {
    try {
      io_.run();
      break;
    } catch (const std::exception& e) {
      ++exceptions_;
      std::cerr << "warning: " << cfg_.who << ": exception while handling a message: " << e.what()
                << "; skipped\n";
    }
  }
  return exit_code_;
}

void ServerSession::arm_init_retry() {
  init_retry_.expires_after(1s);
  init_retry_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || connected_ || finished_) return;
    udp_.send(init_command_);  // UDP may have lost it, or the server is not up yet
    arm_init_retry();
  });
}

void ServerSession::arm_watchdog() {
  watchdog_.expires_after(100ms);
  watchdog_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || finished_) return;
    const auto now = std::chrono::steady_clock::now();
    const double silent = std::chrono::duration<double>(now - last_message_).count();
    const double limit =
        connected_ ? std::min(cfg_.server_timeout_s, cfg_.lost_after_s) : cfg_.server_timeout_s;
    if (silent > limit) {
      finish(connected_ ? 0 : 1,
             cfg_.who + ": no message from the server for " + std::to_string(silent).substr(0, 4) +
                 " s; exiting",
             false);
      return;
    }
    const double probe_after = std::min(cfg_.probe_after_s, cfg_.server_timeout_s / 2);
    if (connected_ && silent > probe_after &&
        (probes_ == 0 || last_probe_ < last_message_ || now - last_probe_ >= 500ms)) {
      // (done) is a no-op for a live server outside its wait for think answers; a closed port
      // makes the kernel report "connection refused" on our connected socket.
      udp_.send("(done)");
      last_probe_ = now;
      ++probes_;
    }
    arm_watchdog();
  });
}

void ServerSession::finish(int exit_code, const std::string& why, bool send_bye) {
  if (finished_) return;
  finished_ = true;
  exit_code_ = exit_code;
  std::cerr << why << std::endl;
  if (send_bye && connected_) udp_.send("(bye)");
  boost::system::error_code ec;
  watchdog_.cancel();
  init_retry_.cancel();
  signals_.cancel(ec);
  udp_.close();
  io_.stop();
}

}  // namespace parallax::agent
