// The only code that touches sockets: one UDP socket talking to rcssserver with Boost.Asio.
// After the first reply it sends to the port that reply came from (the server's dedicated port
// for this client), connects the socket to it (so ICMP port unreachable is reported as
// "connection refused" once the server is gone) and ignores datagrams from anywhere but the
// server.
#pragma once

#include <boost/asio.hpp>
#include <functional>
#include <string>
#include <string_view>

namespace parallax::net {

class UdpClient {
 public:
  using Handler = std::function<void(std::string_view datagram)>;
  using LostHandler = std::function<void(const std::string& why)>;

  UdpClient(boost::asio::io_context& io, const std::string& host, int port);

  // Sends `text` with the trailing NUL rcssserver expects.
  void send(std::string_view text);
  // Starts receiving; `on_datagram` gets each datagram from the server without trailing NULs.
  // `on_lost` is called when the operating system reports the server's port closed.
  void start(Handler on_datagram, LostHandler on_lost = {});
  void close();

  // Datagrams dropped because they came from a foreign address.
  long foreign_datagrams() const { return foreign_; }
  const boost::asio::ip::udp::endpoint& peer() const { return peer_; }

 private:
  void receive();
  bool from_server(const boost::asio::ip::udp::endpoint& from);
  void report_lost();

  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint init_endpoint_;  // where (init ...) goes
  boost::asio::ip::udp::endpoint peer_;           // where everything else goes
  bool peer_known_ = false;
  boost::asio::ip::udp::endpoint from_;
  std::string buffer_;
  Handler handler_;
  LostHandler lost_handler_;
  long foreign_ = 0;
  bool lost_reported_ = false;
};

}  // namespace parallax::net
