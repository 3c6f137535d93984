// Test helpers for the fault tests: a child process whose output goes to a file, a stand-in
// rcssserver driven cycle by cycle from the test (loopback only), a UDP proxy that drops,
// duplicates and reorders datagrams both ways, and a way to find and run the real rcssserver.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <boost/asio.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace parallax::faults {

namespace asio = boost::asio;
using asio::ip::udp;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

inline const std::string kPlayer = std::string(PARALLAX_BINARY_DIR) + "/parallax_player";
inline const std::string kCoach = std::string(PARALLAX_BINARY_DIR) + "/parallax_coach";

inline std::string temp_path(const std::string& stem) {
  static std::atomic<int> n{0};
  return (std::filesystem::temp_directory_path() /
          ("parallax-faults-" + std::to_string(getpid()) + "-" + std::to_string(n++) + "-" + stem))
      .string();
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A child process with stdout and stderr in a file; killed (SIGKILL) when destroyed.
class LoggedChild {
 public:
  LoggedChild(const std::vector<std::string>& argv, std::string log,
              const std::vector<std::string>& env = {})
      : log_(std::move(log)) {
    pid_ = fork();
    if (pid_ == 0) {
      setpgid(0, 0);
      const int fd = open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, 1);
        dup2(fd, 2);
      }
      for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  LoggedChild(const LoggedChild&) = delete;
  LoggedChild& operator=(const LoggedChild&) = delete;
  ~LoggedChild() { kill_now(); }
  void kill_now() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      exited_ = true;
    }
  }
  // Exit code (128 + signal when killed by one), or -1 when still running after `timeout`.
  int wait_for(std::chrono::milliseconds timeout) {
    const auto end = Clock::now() + timeout;
    do {
      int status = 0;
      if (!exited_ && waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      if (exited_) return code_;
      std::this_thread::sleep_for(5ms);
    } while (Clock::now() < end);
    return -1;
  }
  bool running() { return wait_for(0ms) == -1; }
  void signal(int sig) { kill(pid_, sig); }
  std::string output() const { return read_file(log_); }
  // Waits until the output contains `text`.
  bool wait_output(const std::string& text, std::chrono::milliseconds timeout) const {
    const auto end = Clock::now() + timeout;
    while (Clock::now() < end) {
      if (output().find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }

 private:
  std::string log_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int code_ = -1;
};

inline udp::endpoint loopback(unsigned short port = 0) {
  return udp::endpoint(asio::ip::make_address("127.0.0.1"), port);
}

inline void send_text(udp::socket& s, const udp::endpoint& to, const std::string& text) {
  std::string d = text;
  d.push_back('\0');
  boost::system::error_code ec;
  s.send_to(asio::buffer(d), to, 0, ec);
}

// Every datagram waiting on `s` within `timeout` (stops early once `until` is seen, if given).
inline std::vector<std::string> drain(udp::socket& s, std::chrono::milliseconds timeout,
                                      udp::endpoint* from = nullptr,
                                      const std::string& until = "") {
  std::vector<std::string> out;
  const auto end = Clock::now() + timeout;
  std::array<char, 16384> buf{};
  s.non_blocking(true);
  while (Clock::now() < end) {
    boost::system::error_code ec;
    udp::endpoint f;
    const std::size_t n = s.receive_from(asio::buffer(buf), f, 0, ec);
    if (!ec) {
      std::string d(buf.data(), n);
      while (!d.empty() && d.back() == '\0') d.pop_back();
      if (from) *from = f;
      out.push_back(d);
      if (!until.empty() && d.find(until) != std::string::npos) break;
      continue;
    }
    std::this_thread::sleep_for(1ms);
  }
  return out;
}

inline const char* kSenseBody =
    "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
    "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
    "(change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) "
    "(count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) "
    "(focus_point 0 0))";

inline bool has_body_command(const std::string& s) {
  for (const char* c : {"(dash ", "(turn ", "(kick ", "(tackle ", "(catch ", "(move "})
    if (s.find(c) != std::string::npos) return true;
  return false;
}

// A stand-in rcssserver in synch mode, driven by the test one cycle at a time: an init port, and
// for every accepted client a dedicated socket on a new port (as the real server does).
class StandInServer {
 public:
  StandInServer() : init_(io_) {
    init_.open(udp::v4());
    init_.bind(loopback());
  }
  unsigned short port() const { return init_.local_endpoint().port(); }

  struct Client {
    std::unique_ptr<udp::socket> socket;
    udp::endpoint peer;
  };

  // Waits for (init ...) or (reconnect ...) on the init port and answers it from a new socket with
  // `reply` (e.g. "(init l 2 play_on)"); "" answers nothing. Returns the request, "" on timeout.
  std::string accept(std::chrono::milliseconds timeout, const std::string& reply,
                     bool synch = true) {
    udp::endpoint from;
    for (const auto& d : drain(init_, timeout, &from, "(")) {
      if (d.rfind("(init", 0) != 0 && d.rfind("(reconnect", 0) != 0) continue;
      if (reply.empty()) return d;
      if (reply.rfind("(error", 0) == 0) {
        send_text(init_, from, reply);
        return d;
      }
      Client c{std::make_unique<udp::socket>(io_), from};
      c.socket->open(udp::v4());
      c.socket->bind(loopback());
      send_text(*c.socket, from, reply);
      send_text(*c.socket, from, std::string("(server_param (synch_mode ") + (synch ? "1" : "0") + "))");
      client_ = std::move(c);
      return d;
    }
    return "";
  }
  bool has_client() const { return client_.socket != nullptr; }
  const udp::endpoint& client_endpoint() const { return client_.peer; }
  unsigned short dedicated_port() const { return client_.socket->local_endpoint().port(); }

  struct Cycle {
    bool done = false;
    int dones = 0;
    bool body = false;
    std::vector<std::string> received;
  };
  // One synch cycle: sense_body and (think), then whatever the client sends until its (done) or
  // `wait`. In play_on, sends nothing else: the player decides without a see.
  Cycle cycle(std::chrono::milliseconds wait = 100ms) {
    Cycle c;
    ++time_;
    std::string sb = kSenseBody;
    sb.replace(sb.find(" 0 "), 3, " " + std::to_string(time_) + " ");
    send_text(*client_.socket, client_.peer, sb);
    send_text(*client_.socket, client_.peer, "(think)");
    c.received = drain(*client_.socket, wait, nullptr, "(done)");
    for (const auto& d : c.received) {
      if (d.find("(done)") != std::string::npos) {
        c.done = true;
        ++c.dones;
      }
      c.body = c.body || has_body_command(d);
    }
    // Anything the client sent late still counts for this cycle's (done) tally.
    for (const auto& d : drain(*client_.socket, 2ms))
      if (d.find("(done)") != std::string::npos) ++c.dones;
    return c;
  }
  void send(const std::string& text) { send_text(*client_.socket, client_.peer, text); }
  // What the client sends, unprompted, within `timeout`.
  std::vector<std::string> listen(std::chrono::milliseconds timeout) {
    return drain(*client_.socket, timeout);
  }
  // The server dies: every socket closes, so the client's next datagram meets a closed port.
  void close() {
    boost::system::error_code ec;
    if (client_.socket) client_.socket->close(ec);
    init_.close(ec);
  }

 private:
  asio::io_context io_;
  udp::socket init_;
  Client client_;
  int time_ = 0;
};

// A UDP proxy in front of a server: the client talks to port(), the proxy talks to the server
// from its own socket, and mirrors every server port the client hears from with a socket of its
// own (so the client still follows the server's dedicated port). Each datagram, both ways, is
// dropped, duplicated or held back behind the next one (reordered) with the given shares.
class UdpProxy {
 public:
  struct Shares {
    double drop = 0, duplicate = 0, reorder = 0;
  };
  UdpProxy(udp::endpoint server, Shares shares, unsigned seed = 1)
      : server_init_(server), shares_(shares), rng_(seed), front_(io_), upstream_(io_),
        flush_(io_) {
    front_.open(udp::v4());
    front_.bind(loopback());
    upstream_.open(udp::v4());
    upstream_.bind(loopback());
    receive_front();
    receive_upstream();
    thread_ = std::thread([this] { io_.run(); });
  }
  ~UdpProxy() {
    io_.stop();
    thread_.join();
  }
  unsigned short port() const { return front_.local_endpoint().port(); }
  udp::endpoint client() {
    std::lock_guard<std::mutex> lock(mutex_);
    return client_;
  }
  long dropped() const { return dropped_; }
  long duplicated() const { return duplicated_; }
  long reordered() const { return reordered_; }
  long forwarded() const { return forwarded_; }

 private:
  struct Mirror {
    std::unique_ptr<udp::socket> socket;
    udp::endpoint from;
    std::string buffer = std::string(16384, '\0');
  };
  enum Dir { kUp = 0, kDown = 1 };

  void receive_front() {
    front_.async_receive_from(asio::buffer(front_buf_), front_from_,
                              [this](const boost::system::error_code& ec, std::size_t n) {
                                if (ec) return;
                                {
                                  std::lock_guard<std::mutex> lock(mutex_);
                                  client_ = front_from_;
                                }
                                forward(kUp, std::string(front_buf_.data(), n), server_init_, nullptr);
                                receive_front();
                              });
  }
  void receive_upstream() {
    upstream_.async_receive_from(
        asio::buffer(up_buf_), up_from_, [this](const boost::system::error_code& ec, std::size_t n) {
          if (!ec) {
            udp::socket* out = &front_;
            if (up_from_ != server_init_) {
              auto it = mirrors_.find(up_from_.port());
              if (it == mirrors_.end()) it = add_mirror(up_from_);
              out = it->second->socket.get();
            }
            forward(kDown, std::string(up_buf_.data(), n), client(), out);
          }
          if (ec != asio::error::operation_aborted) receive_upstream();
        });
  }
  std::map<unsigned short, std::unique_ptr<Mirror>>::iterator add_mirror(const udp::endpoint& server_port) {
    auto m = std::make_unique<Mirror>();
    m->socket = std::make_unique<udp::socket>(io_);
    m->socket->open(udp::v4());
    m->socket->bind(loopback());
    Mirror* raw = m.get();
    auto it = mirrors_.emplace(server_port.port(), std::move(m)).first;
    receive_mirror(raw, server_port);
    return it;
  }
  void receive_mirror(Mirror* m, udp::endpoint server_port) {
    m->socket->async_receive_from(asio::buffer(m->buffer), m->from,
                                  [this, m, server_port](const boost::system::error_code& ec, std::size_t n) {
                                    if (ec) return;
                                    forward(kUp, std::string(m->buffer.data(), n), server_port, nullptr);
                                    receive_mirror(m, server_port);
                                  });
  }
  // Up: from upstream_ to `to`. Down: from `out` to the client.
  void forward(Dir dir, std::string datagram, udp::endpoint to, udp::socket* out) {
    std::uniform_real_distribution<double> u(0, 1);
    auto emit = [this, dir](const std::string& d, const udp::endpoint& t, udp::socket* o) {
      boost::system::error_code ec;
      (dir == kUp ? upstream_ : *o).send_to(asio::buffer(d), t, 0, ec);
      ++forwarded_;
    };
    if (u(rng_) < shares_.drop) {
      ++dropped_;
      return;
    }
    Held& held = held_[dir];
    if (!held.datagram && u(rng_) < shares_.reorder) {
      ++reordered_;
      held = Held{datagram, to, out};
      flush_.expires_after(20ms);  // nothing came after it: let it go anyway, late
      flush_.async_wait([this](const boost::system::error_code& ec) {
        if (ec) return;
        for (int d = 0; d < 2; ++d) release(static_cast<Dir>(d));
      });
      return;
    }
    emit(datagram, to, out);
    if (u(rng_) < shares_.duplicate) {
      ++duplicated_;
      emit(datagram, to, out);
    }
    release(dir);  // the held one goes after the one that overtook it
  }
  void release(Dir dir) {
    Held& held = held_[dir];
    if (!held.datagram) return;
    boost::system::error_code ec;
    (dir == kUp ? upstream_ : *held.out).send_to(asio::buffer(*held.datagram), held.to, 0, ec);
    ++forwarded_;
    held.datagram.reset();
  }

  struct Held {
    std::optional<std::string> datagram;
    udp::endpoint to;
    udp::socket* out = nullptr;
  };

  udp::endpoint server_init_;
  Shares shares_;
  std::mt19937 rng_;
  asio::io_context io_;
  udp::socket front_, upstream_;
  asio::steady_timer flush_;
  std::array<char, 16384> front_buf_{}, up_buf_{};
  udp::endpoint front_from_, up_from_;
  std::mutex mutex_;
  udp::endpoint client_;
  std::map<unsigned short, std::unique_ptr<Mirror>> mirrors_;
  Held held_[2];
  std::atomic<long> dropped_{0}, duplicated_{0}, reordered_{0}, forwarded_{0};
  std::thread thread_;
};

// The real rcssserver: $RCSSSERVER, else rcssserver on PATH; empty when absent.
inline std::string find_rcssserver() {
  if (const char* env = std::getenv("RCSSSERVER"); env && *env && access(env, X_OK) == 0) return env;
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      const std::string candidate = dir + "/rcssserver";
      if (!dir.empty() && access(candidate.c_str(), X_OK) == 0) return candidate;
    }
  }
  return "";
}

// Three free consecutive UDP ports at or above 20000 (loopback), picked at random.
inline unsigned short free_port_triple() {
  std::mt19937 rng(static_cast<unsigned>(Clock::now().time_since_epoch().count()) ^ getpid());
  std::uniform_int_distribution<int> pick(2000, 2900);
  for (int attempt = 0; attempt < 50; ++attempt) {
    const auto base = static_cast<unsigned short>(pick(rng) * 10);
    asio::io_context io;
    bool ok = true;
    std::vector<std::unique_ptr<udp::socket>> probes;
    for (int i = 0; i < 3 && ok; ++i) {
      auto s = std::make_unique<udp::socket>(io);
      boost::system::error_code ec;
      s->open(udp::v4(), ec);
      s->bind(udp::endpoint(udp::v4(), static_cast<unsigned short>(base + i)), ec);
      ok = !ec;
      probes.push_back(std::move(s));
    }
    if (ok) return base;
  }
  return 0;
}

// A real rcssserver on loopback with a fresh configuration directory and no logs.
class RealServer {
 public:
  RealServer(const std::string& binary, bool synch, unsigned short port)
      : port_(port), conf_(temp_path("rcss-conf")) {
    std::filesystem::create_directories(conf_);
    const std::string p = std::to_string(port);
    child_ = std::make_unique<LoggedChild>(
        std::vector<std::string>{binary, "server::port=" + p,
                                 "server::coach_port=" + std::to_string(port + 1),
                                 "server::olcoach_port=" + std::to_string(port + 2),
                                 std::string("server::synch_mode=") + (synch ? "true" : "false"),
                                 "server::auto_mode=false", "server::game_logging=false",
                                 "server::text_logging=false"},
        conf_ + "/server.log", std::vector<std::string>{"RCSS_CONF_DIR=" + conf_});
  }
  ~RealServer() {
    child_->kill_now();
    std::error_code ec;
    std::filesystem::remove_all(conf_, ec);
  }
  unsigned short port() const { return port_; }
  LoggedChild& process() { return *child_; }

 private:
  unsigned short port_;
  std::string conf_;
  std::unique_ptr<LoggedChild> child_;
};

}  // namespace parallax::faults
