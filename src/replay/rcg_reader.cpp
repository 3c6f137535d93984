// Game-log reader; see rcg_reader.h. Show lines are parsed with a hand-written cursor (not the
// general S-expression reader) because a match has ~6000 of them with 22 players each.
#include "replay/rcg_reader.h"

#include <cstdlib>
#include <cstring>

#include "replay/gz_line_reader.h"
#include "rcss/sexp.h"

namespace parallax::replay {

namespace {

// A forward-only cursor over one line; every read reports failure instead of throwing.
class Cursor {
 public:
  explicit Cursor(std::string_view s) : s_(s) {}
  void skip_ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
  }
  bool eat(char c) {
    skip_ws();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  char peek() {
    skip_ws();
    return i_ < s_.size() ? s_[i_] : '\0';
  }
  bool peek_number() {
    const char c = peek();
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
  }
  std::string_view atom() {
    skip_ws();
    const std::size_t b = i_;
    while (i_ < s_.size() && s_[i_] != ' ' && s_[i_] != '(' && s_[i_] != ')') ++i_;
    return s_.substr(b, i_ - b);
  }
  // The next atom, NUL-terminated in `buf` for strtod/strtol; its length, or 0 when unusable.
  std::size_t atom_cstr(char (&buf)[64]) {
    const std::string_view a = atom();
    if (a.empty() || a.size() > 63) return 0;
    std::memcpy(buf, a.data(), a.size());
    buf[a.size()] = '\0';
    return a.size();
  }
  bool number(double& out) {
    char buf[64];
    const std::size_t n = atom_cstr(buf);
    char* end = nullptr;
    if (n == 0) return false;
    out = std::strtod(buf, &end);
    return end == buf + n;
  }
  bool integer(long& out, int base = 10) {
    char buf[64];
    const std::size_t n = atom_cstr(buf);
    char* end = nullptr;
    if (n == 0) return false;
    out = std::strtol(buf, &end, base);
    return end == buf + n;
  }
  // Skips the rest of the current list (the opening parenthesis already eaten).
  bool skip_list() {
    int depth = 1;
    while (i_ < s_.size() && depth > 0) {
      if (s_[i_] == '(') ++depth;
      if (s_[i_] == ')') --depth;
      ++i_;
    }
    return depth == 0;
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

bool read_vec(Cursor& c, Vec2& v) {
  double x, y;
  if (!c.number(x) || !c.number(y)) return false;
  v = Vec2(x, y);
  return true;
}

// ((l 1) TYPE STATE X Y VX VY BODY NECK [PX PY] (v h W) (fp D A) (s S E R C) [(f l 1)] (c ...))
bool parse_player(Cursor& c, RcgPlayer& p) {
  if (!c.eat('(')) return false;
  const std::string_view side = c.atom();
  long unum, type, state;
  if (side.size() != 1 || !c.integer(unum) || !c.eat(')')) return false;
  if (!c.integer(type) || !c.integer(state, 0)) return false;
  p.side = side[0];
  p.unum = static_cast<int>(unum);
  p.type = static_cast<int>(type);
  p.state = static_cast<unsigned>(state);
  if (!read_vec(c, p.pos) || !read_vec(c, p.vel) || !c.number(p.body) || !c.number(p.neck)) return false;
  p.pointing = c.peek_number();
  if (p.pointing && !read_vec(c, p.point)) return false;
  while (c.eat('(')) {
    const std::string_view tag = c.atom();
    if (tag == "v") {
      p.view_high = c.atom() == "h";
      if (!c.number(p.view_width)) return false;
    } else if (tag == "fp") {
      if (!c.number(p.focus_dist) || !c.number(p.focus_dir)) return false;
    } else if (tag == "s") {
      if (!c.number(p.stamina) || !c.number(p.effort) || !c.number(p.recovery)) return false;
      if (c.peek_number() && !c.number(p.capacity)) return false;
    } else if (tag == "f") {
      const std::string_view fs = c.atom();
      long fu;
      if (fs.size() != 1 || !c.integer(fu)) return false;
      p.focus_side = fs[0];
      p.focus_unum = static_cast<int>(fu);
    } else if (tag == "c") {
      for (int k = 0; k < kCounterSlots && c.peek_number(); ++k) {
        long v;
        if (!c.integer(v)) return false;
        p.counters[k] = static_cast<int>(v);
      }
    } else {
      if (!c.skip_list()) return false;
      continue;
    }
    if (!c.eat(')')) return false;
  }
  return c.eat(')');
}

}  // namespace

bool parse_show_line(std::string_view line, RcgShow& out) {
  Cursor c(line);
  long t;
  if (!c.eat('(') || c.atom() != "show" || !c.integer(t)) return false;
  out.time = static_cast<int>(t);
  for (auto& p : out.players) p = RcgPlayer{};
  while (c.peek() == '(') {
    c.eat('(');
    if (c.peek() != '(') return false;
    // Look at the object's name: (b) or (l N)/(r N).
    Cursor probe = c;
    probe.eat('(');
    const std::string_view name = probe.atom();
    if (name == "b") {
      c = probe;
      if (!c.eat(')') || !read_vec(c, out.ball.pos) || !read_vec(c, out.ball.vel) || !c.eat(')'))
        return false;
      continue;
    }
    RcgPlayer p;
    if (!parse_player(c, p)) return false;
    if ((p.side == 'l' || p.side == 'r') && p.unum >= 1 && p.unum <= 11)
      out.players[RcgShow::index(p.side, p.unum)] = p;
  }
  return c.eat(')');
}

const rcss::PlayerType& RcgLog::type_of(const RcgPlayer& p) const {
  if (p.type >= 0 && p.type < static_cast<int>(types.size())) return types[p.type];
  static const rcss::PlayerType fallback = rcss::default_player_type(rcss::ServerParams{});
  return types.empty() ? fallback : types[0];
}

std::optional<RcgLog> read_rcg(const std::string& path, std::string* error) {
  auto fail = [&](const std::string& why) -> std::optional<RcgLog> {
    if (error) *error = why;
    return std::nullopt;
  };
  GzLineReader in(path);
  if (!in.is_open()) return fail("cannot open " + path);
  RcgLog log;
  std::string line;
  if (!in.next(line) || line.rfind("ULG", 0) != 0) return fail("not a text rcg: " + path);
  log.version = std::atoi(line.c_str() + 3);
  auto problem = [&](const std::string& what) { log.problems.push_back({in.line_number(), what}); };
  rcss::PlayMode mode;
  int last_time = -1, stoppage = 0;
  while (in.next(line)) {
    if (in.last_line_unterminated()) {
      problem("the file ends inside this line (truncated)");
      break;
    }
    if (line.rfind("(show ", 0) == 0) {
      RcgShow s;
      if (!parse_show_line(line, s)) {
        problem("malformed show line");
        continue;
      }
      if (s.time < last_time) problem("show time goes back from " + std::to_string(last_time));
      stoppage = s.time == last_time ? stoppage + 1 : 0;
      last_time = s.time;
      s.stoppage_index = stoppage;
      s.playmode = mode;
      log.shows.push_back(s);
    } else if (line.rfind("(playmode ", 0) == 0) {
      Cursor c(line);
      long t;
      c.eat('(');
      c.atom();
      if (!c.integer(t)) {
        problem("malformed playmode line");
        continue;
      }
      const std::string_view name = c.atom();
      if (auto m = rcss::parse_play_mode(name)) {
        mode = *m;
        log.playmodes.push_back({static_cast<int>(t), mode});
      } else {
        problem("unknown play mode '" + std::string(name) + "'");
      }
    } else if (line.rfind("(team ", 0) == 0) {
      Cursor c(line);
      long t, sl, sr;
      c.eat('(');
      c.atom();
      if (!c.integer(t)) {
        problem("malformed team line");
        continue;
      }
      log.team_left = std::string(c.atom());
      log.team_right = std::string(c.atom());
      if (c.integer(sl) && c.integer(sr) && sl >= 0 && sr >= 0)
        log.scores.push_back({static_cast<int>(t), static_cast<int>(sl), static_cast<int>(sr)});
      else
        problem("malformed team line (scores)");
    } else if (line.rfind("(server_param ", 0) == 0 || line.rfind("(player_param ", 0) == 0 ||
               line.rfind("(player_type ", 0) == 0) {
      rcss::SExpLimits limits;
      limits.max_length = 1 << 20;
      const rcss::SExpResult r = rcss::read_sexp(line, limits);
      if (!r.value) {
        problem("malformed parameter line");
        continue;
      }
      if (line.rfind("(server_param ", 0) == 0) {
        rcss::read_params(*r.value, log.server);
      } else if (line.rfind("(player_param ", 0) == 0) {
        rcss::read_params(*r.value, log.player);
      } else {
        rcss::PlayerType t = rcss::default_player_type(log.server);
        rcss::read_params(*r.value, t);
        if (t.id < 0 || t.id > 1000) {
          problem("player type id out of range");
          continue;
        }
        if (t.id >= static_cast<int>(log.types.size())) log.types.resize(t.id + 1);
        log.types[t.id] = t;
      }
    }
  }
  if (!in.error().empty())
    log.problems.push_back({in.line_number() + 1, "read error after this line: " + in.error()});
  if (log.shows.empty()) return fail("no show lines in " + path);
  return log;
}

}  // namespace parallax::replay
