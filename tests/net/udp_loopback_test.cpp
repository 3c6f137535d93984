// End to end over loopback: a fake server answers init from a new port, as rcssserver does, and
// the real parallax_player binary must send everything after that to the new port.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "support/process.h"

namespace parallax {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;
using namespace std::chrono_literals;

const std::string kPlayer = std::string(PARALLAX_BINARY_DIR) + "/parallax_player";

// Receives one datagram within `timeout`; "" on timeout.
std::string receive(udp::socket& s, udp::endpoint& from, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  std::array<char, 16384> buf{};
  s.non_blocking(true);
  while (std::chrono::steady_clock::now() < end) {
    boost::system::error_code ec;
    const std::size_t n = s.receive_from(asio::buffer(buf), from, 0, ec);
    if (!ec) return std::string(buf.data(), n);
    std::this_thread::sleep_for(2ms);
  }
  return "";
}

void send(udp::socket& s, const udp::endpoint& to, const std::string& text) {
  std::string d = text;
  d.push_back('\0');
  s.send_to(asio::buffer(d), to);
}

const char* kSenseBody =
    "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
    "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
    "(change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) "
    "(count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) "
    "(focus_point 0 0))";

class FakeServer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kPlayer)) GTEST_SKIP() << kPlayer << " not built";
    init_port_.open(udp::v4());
    init_port_.bind(udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
    dedicated_.open(udp::v4());
    dedicated_.bind(udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  }
  std::string port() const { return std::to_string(init_port_.local_endpoint().port()); }

  asio::io_context io_;
  udp::socket init_port_{io_};
  udp::socket dedicated_{io_};
};

TEST_F(FakeServer, RepliesFromANewPortAndTheClientFollows) {
  test::ChildProcess player({kPlayer, "--host", "127.0.0.1", "--port", port(), "--team", "LoopT",
                             "--goalie", "--server-timeout", "1"});
  udp::endpoint client;
  const std::string init = receive(init_port_, client, 5000ms);
  ASSERT_FALSE(init.empty()) << "no init arrived";
  EXPECT_EQ(init, std::string("(init LoopT (version 18) (goalie))") + '\0');
  // The reply, and everything after it, comes from the dedicated socket.
  send(dedicated_, client, "(init l 1 before_kick_off)");
  send(dedicated_, client, "(server_param (synch_mode 0))");
  send(dedicated_, client, kSenseBody);
  udp::endpoint from;
  const std::string cmd = receive(dedicated_, from, 2000ms);
  EXPECT_NE(cmd.find("(move "), std::string::npos) << cmd;
  EXPECT_EQ(cmd.back(), '\0');
  EXPECT_EQ(from.port(), client.port());
  // Nothing but a retried init may reach the init port once the reply came.
  udp::endpoint stray;
  EXPECT_EQ(receive(init_port_, stray, 300ms), "");
  // Silence: the client gives up after --server-timeout and exits cleanly.
  EXPECT_EQ(player.wait_for(5000ms), 0);
}

TEST_F(FakeServer, InitErrorEndsTheProcessWithTheServerText) {
  test::ChildProcess player({kPlayer, "--port", port(), "--team", "LoopT", "--server-timeout", "2"});
  udp::endpoint client;
  ASSERT_FALSE(receive(init_port_, client, 5000ms).empty());
  send(init_port_, client, "(error no_more_team_or_player_or_goalie)");
  EXPECT_EQ(player.wait_for(3000ms), 1);
}

TEST_F(FakeServer, SurvivesHostileDatagramsAndAnswersThinkWithDone) {
  test::ChildProcess player({kPlayer, "--port", port(), "--team", "LoopT", "--server-timeout", "1"});
  udp::endpoint client;
  ASSERT_FALSE(receive(init_port_, client, 5000ms).empty());
  send(dedicated_, client, "(init r 3 before_kick_off)");
  for (const std::string& bad : std::vector<std::string>{"(see 1 ((b) 1", "garbage\x01\x02", "((((((((((((((((((((((x",
                                "(unknown 1 2)", std::string(9000, 'x')}) {
    send(dedicated_, client, bad);
  }
  send(dedicated_, client, kSenseBody);
  send(dedicated_, client, "(think)");
  udp::endpoint from;
  std::string all;
  for (int i = 0; i < 3 && all.find("(done)") == std::string::npos; ++i)
    all += receive(dedicated_, from, 1000ms);
  EXPECT_NE(all.find("(done)"), std::string::npos) << all;
  EXPECT_EQ(player.wait_for(5000ms), 0);
}

TEST_F(FakeServer, SigtermSendsBye) {
  test::ChildProcess player({kPlayer, "--port", port(), "--team", "LoopT"});
  udp::endpoint client;
  ASSERT_FALSE(receive(init_port_, client, 5000ms).empty());
  send(dedicated_, client, "(init l 2 before_kick_off)");
  std::this_thread::sleep_for(200ms);
  player.signal(SIGTERM);
  udp::endpoint from;
  std::string got;
  for (int i = 0; i < 5 && got.find("(bye)") == std::string::npos; ++i)
    got += receive(dedicated_, from, 500ms);
  EXPECT_NE(got.find("(bye)"), std::string::npos);
  EXPECT_EQ(player.wait_for(3000ms), 0);
}

}  // namespace
}  // namespace parallax
