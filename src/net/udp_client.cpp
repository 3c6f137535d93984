#include "net/udp_client.h"

#include <iostream>

namespace parallax::net {

namespace asio = boost::asio;
using asio::ip::udp;

namespace {
// rcssserver sends at most 8 KB per datagram; twice that leaves room for any future growth.
constexpr std::size_t kReceiveBufferSize = 16 * 1024;

udp::endpoint resolve(asio::io_context& io, const std::string& host, int port) {
  udp::resolver resolver(io);
  const auto results = resolver.resolve(udp::v4(), host, std::to_string(port));
  return *results.begin();
}
}  // namespace

UdpClient::UdpClient(asio::io_context& io, const std::string& host, int port)
    : socket_(io, udp::endpoint(udp::v4(), 0)),
      init_endpoint_(resolve(io, host, port)),
      peer_(init_endpoint_),
      buffer_(kReceiveBufferSize, '\0') {
  socket_.set_option(asio::socket_base::receive_buffer_size(256 * 1024));
}

void UdpClient::send(std::string_view text) {
  std::string datagram(text);
  datagram.push_back('\0');
  boost::system::error_code ec;
  socket_.send_to(asio::buffer(datagram), peer_, 0, ec);
  if (!ec) return;
  if (ec == asio::error::connection_refused && peer_known_) {
    // The kernel reported an earlier ICMP port unreachable on this send: the server is gone.
    report_lost();
    return;
  }
  std::cerr << "warning: send failed: " << ec.message() << "\n";
}

void UdpClient::report_lost() {
  if (lost_reported_ || !lost_handler_) return;
  lost_reported_ = true;
  // Never from inside send(): the caller may still be in the middle of a handler.
  asio::post(socket_.get_executor(), [this] { lost_handler_("the server's port is closed"); });
}

void UdpClient::start(Handler on_datagram, LostHandler on_lost) {
  handler_ = std::move(on_datagram);
  lost_handler_ = std::move(on_lost);
  receive();
}

void UdpClient::close() {
  boost::system::error_code ec;
  socket_.close(ec);
}

bool UdpClient::from_server(const udp::endpoint& from) {
  if (from.address() != init_endpoint_.address()) return false;
  if (!peer_known_) {
    // The first reply comes from the server's socket dedicated to us: talk to it from now on.
    peer_ = from;
    peer_known_ = true;
    // Connected, the socket gets the ICMP errors of its datagrams reported (Linux drops them for
    // unconnected UDP sockets), and the kernel itself filters out every other sender.
    boost::system::error_code ec;
    socket_.connect(peer_, ec);
    if (ec) std::cerr << "warning: connect to the server's port failed: " << ec.message() << "\n";
    return true;
  }
  return from == peer_ || from == init_endpoint_;
}

void UdpClient::receive() {
  socket_.async_receive_from(
      asio::buffer(buffer_), from_, [this](const boost::system::error_code& ec, std::size_t n) {
        if (ec == asio::error::operation_aborted) return;
        if (!ec) {
          if (from_server(from_)) {
            std::string_view msg(buffer_.data(), n);
            while (!msg.empty() && msg.back() == '\0') msg.remove_suffix(1);
            if (handler_) handler_(msg);
          } else {
            ++foreign_;
          }
        } else if (ec == asio::error::connection_refused) {
          // ICMP port unreachable: once the server has answered, this means it is gone.
          if (peer_known_) report_lost();
        } else {
          std::cerr << "warning: receive failed: " << ec.message() << "\n";
        }
        if (socket_.is_open()) receive();
      });
}

}  // namespace parallax::net
