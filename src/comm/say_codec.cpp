#include "comm/say_codec.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace parallax::comm {

namespace {

constexpr double kMinX = -54.0, kMaxX = 54.0, kMinY = -35.0, kMaxY = 35.0, kMaxVel = 3.0;
constexpr int kBase = 71;
constexpr int kTypes = 2;  // 0 ball, 1 players
constexpr int kPlayerSlots = 23;  // 0 none, 1..11 teammates, 12..22 opponents
constexpr int kBallExtraSlots = kPlayerSlots + 11;  // + 23..33 pass receivers

int levels(double lo, double hi, double step) { return static_cast<int>(std::lround((hi - lo) / step)) + 1; }
int quantise(double v, double lo, double hi, double step) {
  return static_cast<int>(std::lround((std::clamp(v, lo, hi) - lo) / step));
}
double unquantise(int q, double lo, double step) { return lo + q * step; }

// Mixed-radix number: fields pushed least significant first.
class Packer {
 public:
  void push(std::uint64_t value, std::uint64_t radix) {
    value_ += scale_ * value;
    scale_ *= radix;
  }
  std::uint64_t value() const { return value_; }
  std::uint64_t capacity() const { return scale_; }

 private:
  std::uint64_t value_ = 0, scale_ = 1;
};

class Unpacker {
 public:
  explicit Unpacker(std::uint64_t v) : v_(v) {}
  int pop(std::uint64_t radix) {
    const auto r = static_cast<int>(v_ % radix);
    v_ /= radix;
    return r;
  }
  std::uint64_t rest() const { return v_; }

 private:
  std::uint64_t v_;
};

bool finite(const geom::Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

int slot_of(const HeardPlayer& p) { return p.teammate ? p.unum : 11 + p.unum; }

std::optional<std::string> to_text(std::uint64_t v, int max_len) {
  if (max_len < kMessageLength) return std::nullopt;
  std::string s(kMessageLength, '0');
  for (int i = 0; i < kMessageLength; ++i) {
    s[static_cast<std::size_t>(i)] = kAlphabet[v % kBase];
    v /= kBase;
  }
  if (v != 0) return std::nullopt;  // does not fit (cannot happen with the ranges above)
  return s;
}

void push_pos(Packer& p, const geom::Vec2& pos, double step) {
  p.push(static_cast<std::uint64_t>(quantise(pos.x(), kMinX, kMaxX, step)), static_cast<std::uint64_t>(levels(kMinX, kMaxX, step)));
  p.push(static_cast<std::uint64_t>(quantise(pos.y(), kMinY, kMaxY, step)), static_cast<std::uint64_t>(levels(kMinY, kMaxY, step)));
}

geom::Vec2 pop_pos(Unpacker& u, double step) {
  const int qx = u.pop(static_cast<std::uint64_t>(levels(kMinX, kMaxX, step)));
  const int qy = u.pop(static_cast<std::uint64_t>(levels(kMinY, kMaxY, step)));
  return {unquantise(qx, kMinX, step), unquantise(qy, kMinY, step)};
}

// The capacity of each message type's payload, to reject values no encoder makes.
std::uint64_t ball_capacity() {
  Packer p;
  push_pos(p, {0, 0}, kBallStep);
  const auto v = static_cast<std::uint64_t>(levels(-kMaxVel, kMaxVel, kVelStep));
  p.push(0, v);
  p.push(0, v);
  p.push(0, 4);
  p.push(0, kBallExtraSlots);
  push_pos(p, {0, 0}, kPlayerStep);
  return p.capacity();
}
std::uint64_t players_capacity() {
  Packer p;
  for (int i = 0; i < 3; ++i) {
    p.push(0, kPlayerSlots);
    push_pos(p, {0, 0}, kPlayersStep);
  }
  return p.capacity();
}

}  // namespace

std::optional<std::string> encode(const BallReport& b, int max_len) {
  if (!finite(b.pos) || !finite(b.vel) || b.sigma_class < 0 || b.sigma_class > 3) return std::nullopt;
  if (b.pass_receiver < 0 || b.pass_receiver > 11) return std::nullopt;
  if (b.player && (b.player->unum < 1 || b.player->unum > 11 || !finite(b.player->pos))) return std::nullopt;
  Packer p;
  p.push(0, kTypes);
  push_pos(p, b.pos, kBallStep);
  const auto v = static_cast<std::uint64_t>(levels(-kMaxVel, kMaxVel, kVelStep));
  p.push(static_cast<std::uint64_t>(quantise(b.vel.x(), -kMaxVel, kMaxVel, kVelStep)), v);
  p.push(static_cast<std::uint64_t>(quantise(b.vel.y(), -kMaxVel, kMaxVel, kVelStep)), v);
  p.push(static_cast<std::uint64_t>(b.sigma_class), 4);
  int slot = 0;
  geom::Vec2 ppos(0, 0);
  if (b.pass_receiver > 0) {
    slot = kPlayerSlots - 1 + b.pass_receiver;
  } else if (b.player) {
    slot = slot_of(*b.player);
    ppos = b.player->pos;
  }
  p.push(static_cast<std::uint64_t>(slot), kBallExtraSlots);
  push_pos(p, ppos, kPlayerStep);
  return to_text(p.value(), max_len);
}

std::optional<std::string> encode(const PlayersReport& r, int max_len) {
  if (r.players.empty() || r.players.size() > 3) return std::nullopt;
  Packer p;
  p.push(1, kTypes);
  for (std::size_t i = 0; i < 3; ++i) {
    if (i < r.players.size()) {
      const HeardPlayer& h = r.players[i];
      if (h.unum < 1 || h.unum > 11 || !finite(h.pos)) return std::nullopt;
      p.push(static_cast<std::uint64_t>(slot_of(h)), kPlayerSlots);
      push_pos(p, h.pos, kPlayersStep);
    } else {
      p.push(0, kPlayerSlots);
      push_pos(p, {0, 0}, kPlayersStep);
    }
  }
  return to_text(p.value(), max_len);
}

std::optional<Message> decode(const std::string& text) {
  if (static_cast<int>(text.size()) != kMessageLength) return std::nullopt;
  std::uint64_t v = 0;
  for (int i = kMessageLength - 1; i >= 0; --i) {
    const char c = text[static_cast<std::size_t>(i)];
    const char* at = c ? std::strchr(kAlphabet, c) : nullptr;
    if (!at) return std::nullopt;
    v = v * kBase + static_cast<std::uint64_t>(at - kAlphabet);
  }
  const int type = static_cast<int>(v % kTypes);
  const std::uint64_t payload = v / kTypes;
  Unpacker u(payload);
  Message m;
  if (type == 0) {
    if (payload >= ball_capacity()) return std::nullopt;
    BallReport b;
    b.pos = pop_pos(u, kBallStep);
    const auto vl = static_cast<std::uint64_t>(levels(-kMaxVel, kMaxVel, kVelStep));
    const double vx = unquantise(u.pop(vl), -kMaxVel, kVelStep);
    const double vy = unquantise(u.pop(vl), -kMaxVel, kVelStep);
    b.vel = geom::Vec2(vx, vy);
    b.sigma_class = u.pop(4);
    const int slot = u.pop(kBallExtraSlots);
    const geom::Vec2 ppos = pop_pos(u, kPlayerStep);
    if (slot >= kPlayerSlots) {
      b.pass_receiver = slot - kPlayerSlots + 1;
    } else if (slot > 0) {
      b.player = HeardPlayer{slot <= 11, slot <= 11 ? slot : slot - 11, ppos};
    }
    m.ball = b;
  } else {
    if (payload >= players_capacity()) return std::nullopt;
    PlayersReport r;
    for (int i = 0; i < 3; ++i) {
      const int slot = u.pop(kPlayerSlots);
      const geom::Vec2 pos = pop_pos(u, kPlayersStep);
      if (slot > 0) r.players.push_back(HeardPlayer{slot <= 11, slot <= 11 ? slot : slot - 11, pos});
    }
    if (r.players.empty()) return std::nullopt;
    m.players = r;
  }
  return m;
}

double heard_ball_sigma(int sigma_class) {
  const double q = kBallStep / std::sqrt(12.0);
  const double s = kBallSigmaClasses[std::clamp(sigma_class, 0, 3)];
  return std::sqrt(s * s + q * q);
}

int ball_sigma_class(double sigma) {
  for (int i = 0; i < 3; ++i)
    if (sigma <= kBallSigmaClasses[i]) return i;
  return 3;
}

}  // namespace parallax::comm
