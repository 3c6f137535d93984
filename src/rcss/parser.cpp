#include "rcss/parser.h"

#include <cmath>

#include "rcss/landmarks.h"
#include "rcss/sexp.h"

namespace parallax::rcss {

namespace {

// A reading failure with its reason; the message is then skipped as a whole.
struct Bad {
  std::string why;
};

double num(const SExp& e, const char* what) {
  if (auto v = e.number()) return *v;
  throw Bad{std::string("expected a number for ") + what + ", got '" + to_string(e) + "'"};
}

int integer(const SExp& e, const char* what) {
  if (auto v = e.integer()) return *v;
  throw Bad{std::string("expected an integer for ") + what + ", got '" + to_string(e) + "'"};
}

const SExp& at(const SExp& list, std::size_t i, const char* what) {
  if (!list.is_list() || i >= list.items.size())
    throw Bad{std::string("missing ") + what + " in '" + to_string(list) + "'"};
  return list.items[i];
}

const std::string& atom(const SExp& e, const char* what) {
  if (!e.is_atom()) throw Bad{std::string("expected a word for ") + what};
  return e.text;
}

Side side_of(const SExp& e) {
  if (auto s = parse_side(atom(e, "side"))) return *s;
  throw Bad{"unknown side '" + e.text + "'"};
}

PlayMode mode_of(const SExp& e) {
  if (auto m = parse_play_mode(atom(e, "play mode"))) return *m;
  throw Bad{"unknown play mode '" + e.text + "'"};
}

// Everything after the head, joined as text (for ok/error/warning).
std::string tail_text(const SExp& msg) {
  std::string s;
  for (std::size_t i = 1; i < msg.items.size(); ++i) {
    if (i > 1) s += ' ';
    s += to_string(msg.items[i]);
  }
  return s;
}

void expect_size(const SExp& msg, std::size_t lo, std::size_t hi) {
  if (msg.items.size() < lo || msg.items.size() > hi)
    throw Bad{"wrong number of fields in '" + std::string(msg.head()) + "'"};
}

Message parse_init(const SExp& msg, Receiver receiver) {
  if (msg.items.size() == 3 && msg.items[2].is_atom() && msg.items[2].text == "ok") {
    (void)receiver;
    return CoachInitMsg{side_of(msg.items[1])};
  }
  expect_size(msg, 4, 4);
  InitMsg m;
  m.side = side_of(msg.items[1]);
  m.unum = integer(msg.items[2], "uniform number");
  if (m.unum < 0 || m.unum > 11) throw Bad{"uniform number out of range"};
  m.play_mode = mode_of(msg.items[3]);
  return m;
}

Message parse_reconnect(const SExp& msg) {
  expect_size(msg, 3, 3);
  return ReconnectMsg{side_of(msg.items[1]), mode_of(msg.items[2])};
}

template <typename Params>
void read_param_list(const SExp& msg, Params& out) {
  const auto bad = read_params(msg, out);
  if (!bad.empty()) throw Bad{"unreadable parameter '" + bad.front() + "'"};
}

Message parse_change_player_type(const SExp& msg) {
  expect_size(msg, 2, 4);
  ChangePlayerTypeMsg m;
  if (msg.items.size() == 4) {  // (change_player_type l|r UNUM goalie)
    m.side = side_of(msg.items[1]);
    m.unum = integer(msg.items[2], "uniform number");
    if (atom(msg.items[3], "goalie") != "goalie") throw Bad{"expected 'goalie'"};
    m.goalie = true;
    return m;
  }
  m.unum = integer(msg.items[1], "uniform number");
  if (msg.items.size() == 3) m.type = integer(msg.items[2], "player type");
  return m;
}

ViewWidth width_of(const SExp& e) {
  const std::string& w = atom(e, "view width");
  if (w == "narrow") return ViewWidth::kNarrow;
  if (w == "normal") return ViewWidth::kNormal;
  if (w == "wide") return ViewWidth::kWide;
  throw Bad{"unknown view width '" + w + "'"};
}

ViewQuality quality_of(const SExp& e) {
  const std::string& q = atom(e, "view quality");
  if (q == "high") return ViewQuality::kHigh;
  if (q == "low") return ViewQuality::kLow;
  throw Bad{"unknown view quality '" + q + "'"};
}

// Reads `(name N)` pairs inside a sub-list such as (arm (movable 0) (expires 0) ...).
const SExp* sub(const SExp& list, std::string_view name) {
  for (std::size_t i = 1; i < list.items.size(); ++i)
    if (list.items[i].is_list_headed(name)) return &list.items[i];
  return nullptr;
}

int sub_int(const SExp& list, std::string_view name) {
  const SExp* s = sub(list, name);
  if (!s) throw Bad{"missing (" + std::string(name) + ")"};
  return integer(at(*s, 1, "value"), s->items[0].text.c_str());
}

// The command counters of sense_body, each `(name N)`.
int SenseBodyMsg::*sense_body_counter(std::string_view name) {
  static const std::pair<std::string_view, int SenseBodyMsg::*> counters[] = {
      {"kick", &SenseBodyMsg::kick_count},       {"dash", &SenseBodyMsg::dash_count},
      {"turn", &SenseBodyMsg::turn_count},       {"say", &SenseBodyMsg::say_count},
      {"turn_neck", &SenseBodyMsg::turn_neck_count}, {"catch", &SenseBodyMsg::catch_count},
      {"move", &SenseBodyMsg::move_count},       {"change_view", &SenseBodyMsg::change_view_count},
      {"change_focus", &SenseBodyMsg::change_focus_count}};
  for (const auto& [n, member] : counters)
    if (n == name) return member;
  return nullptr;
}

Message parse_sense_body(const SExp& msg) {
  SenseBodyMsg m;
  m.time = integer(at(msg, 1, "time"), "time");
  for (std::size_t i = 2; i < msg.items.size(); ++i) {
    const SExp& f = msg.items[i];
    const std::string_view h = f.head();
    if (h.empty()) throw Bad{"sense_body field is not a named list"};
    if (h == "view_mode") {
      m.view_quality = quality_of(at(f, 1, "quality"));
      m.view_width = width_of(at(f, 2, "width"));
    } else if (h == "stamina") {
      m.stamina = num(at(f, 1, "stamina"), "stamina");
      m.effort = num(at(f, 2, "effort"), "effort");
      if (f.items.size() > 3) m.capacity = num(f.items[3], "capacity");
    } else if (h == "speed") {
      m.speed_amount = num(at(f, 1, "speed"), "speed");
      m.speed_dir = num(at(f, 2, "speed dir"), "speed dir");
    } else if (h == "head_angle") {
      m.head_angle = num(at(f, 1, "head angle"), "head angle");
    } else if (int SenseBodyMsg::*counter = sense_body_counter(h)) {
      m.*counter = integer(at(f, 1, "count"), f.items[0].text.c_str());
    } else if (h == "arm") {
      m.arm.movable = sub_int(f, "movable");
      m.arm.expires = sub_int(f, "expires");
      if (const SExp* t = sub(f, "target")) {
        m.arm.target_dist = num(at(*t, 1, "dist"), "arm target");
        m.arm.target_dir = num(at(*t, 2, "dir"), "arm target");
      }
      m.arm.count = sub_int(f, "count");
    } else if (h == "focus") {
      const SExp* t = sub(f, "target");
      if (!t) throw Bad{"focus without target"};
      if (t->items.size() == 3) {
        m.focus.side = side_of(t->items[1]);
        m.focus.unum = integer(t->items[2], "focus unum");
      } else if (t->items.size() != 2 || atom(t->items[1], "focus") != "none") {
        throw Bad{"bad focus target"};
      }
      m.focus.count = sub_int(f, "count");
    } else if (h == "tackle") {
      m.tackle.expires = sub_int(f, "expires");
      m.tackle.count = sub_int(f, "count");
    } else if (h == "collision") {
      for (std::size_t k = 1; k < f.items.size(); ++k) {
        const SExp& c = f.items[k];
        if (c.is_atom() && c.text == "none") continue;
        const std::string_view what = c.is_list() ? c.head() : std::string_view(c.text);
        if (what == "ball") m.collision.ball = true;
        else if (what == "player") m.collision.player = true;
        else if (what == "post") m.collision.post = true;
        else throw Bad{"unknown collision kind"};
      }
    } else if (h == "foul") {
      m.foul.charged = sub_int(f, "charged");
      if (const SExp* c = sub(f, "card")) {
        const std::string& card = atom(at(*c, 1, "card"), "card");
        if (card == "yellow") m.foul.card = SenseBodyMsg::Foul::Card::kYellow;
        else if (card == "red") m.foul.card = SenseBodyMsg::Foul::Card::kRed;
        else if (card != "none") throw Bad{"unknown card"};
      }
    } else if (h == "focus_point") {
      m.focus_point_dist = num(at(f, 1, "focus dist"), "focus dist");
      m.focus_point_dir = num(at(f, 2, "focus dir"), "focus dir");
    } else {
      throw Bad{"unknown sense_body field '" + std::string(h) + "'"};
    }
  }
  return m;
}

// The numbers following an object name, plus trailing flags (t / k).
struct ObjectFields {
  std::vector<double> nums;
  bool tackling = false, kicking = false;
};

ObjectFields object_fields(const SExp& obj) {
  ObjectFields f;
  for (std::size_t i = 1; i < obj.items.size(); ++i) {
    const SExp& e = obj.items[i];
    if (e.is_atom() && e.text == "t") {
      f.tackling = true;
    } else if (e.is_atom() && e.text == "k") {
      f.kicking = true;
    } else {
      f.nums.push_back(num(e, "object field"));
    }
  }
  if (f.nums.size() < 2 || f.nums.size() > 7 || f.nums.size() == 5)
    throw Bad{"object with " + std::to_string(f.nums.size()) + " numbers: " + to_string(obj)};
  return f;
}

Polar polar_of(const ObjectFields& f) {
  Polar p;
  p.dist = f.nums[0];
  p.dir = f.nums[1];
  if (f.nums.size() >= 4) {
    p.dist_chg = f.nums[2];
    p.dir_chg = f.nums[3];
  }
  return p;
}

// The landmark name inside (f c t): atoms joined by single spaces.
std::string joined_name(const SExp& name) {
  std::string s;
  for (const SExp& e : name.items) {
    if (!s.empty()) s += ' ';
    s += atom(e, "object name");
  }
  return s;
}

void parse_seen_player(const SExp& name, const SExp& obj, bool close, SeeMsg& m) {
  SeenPlayer p;
  p.close = close;
  if (name.items.size() >= 2) {
    if (!name.items[1].is_string()) throw Bad{"player team is not a quoted string"};
    p.team = name.items[1].text;
  }
  if (name.items.size() >= 3) {
    p.unum = integer(name.items[2], "player number");
    if (*p.unum < 1 || *p.unum > 11) throw Bad{"player number out of range"};
  }
  if (name.items.size() == 4) {
    if (atom(name.items[3], "goalie") != "goalie") throw Bad{"expected 'goalie'"};
    p.goalie = true;
  }
  if (name.items.size() > 4) throw Bad{"player name too long"};
  const ObjectFields f = object_fields(obj);
  p.rel = polar_of(f);
  p.tackling = f.tackling;
  p.kicking = f.kicking;
  switch (f.nums.size()) {
    case 3:
      p.point_dir = f.nums[2];
      p.rel.dist_chg.reset();
      p.rel.dir_chg.reset();
      break;
    case 6:
    case 7:
      p.body_dir = f.nums[4];
      p.head_dir = f.nums[5];
      if (f.nums.size() == 7) p.point_dir = f.nums[6];
      break;
    default:
      break;
  }
  m.players.push_back(std::move(p));
}

Message parse_see(const SExp& msg) {
  SeeMsg m;
  m.time = integer(at(msg, 1, "time"), "time");
  for (std::size_t i = 2; i < msg.items.size(); ++i) {
    const SExp& obj = msg.items[i];
    if (!obj.is_list() || obj.items.empty() || !obj.items[0].is_list() ||
        obj.items[0].items.empty())
      throw Bad{"see object is not ((name) ...)"};
    const SExp& name = obj.items[0];
    const std::string& kind = atom(name.items[0], "object kind");
    if (kind == "f" || kind == "g") {
      const std::string full = joined_name(name);
      const auto idx = landmark_index(full);
      if (!idx) throw Bad{"unknown landmark '" + full + "'"};
      const ObjectFields f = object_fields(obj);
      if (f.nums.size() != 2 && f.nums.size() != 4) throw Bad{"bad landmark fields"};
      m.landmarks.push_back(SeenLandmark{idx, kind == "g", polar_of(f)});
    } else if (kind == "F" || kind == "G") {
      if (name.items.size() != 1) throw Bad{"bad close landmark"};
      const ObjectFields f = object_fields(obj);
      m.landmarks.push_back(SeenLandmark{std::nullopt, kind == "G", polar_of(f)});
    } else if (kind == "l") {
      if (name.items.size() != 2) throw Bad{"bad line name"};
      const std::string& w = atom(name.items[1], "line");
      if (w.size() != 1 || std::string("lrtb").find(w[0]) == std::string::npos)
        throw Bad{"unknown line '" + w + "'"};
      const ObjectFields f = object_fields(obj);
      m.lines.push_back(SeenLine{w[0], f.nums[0], f.nums[1]});
    } else if (kind == "b" || kind == "B") {
      if (name.items.size() != 1) throw Bad{"bad ball name"};
      const ObjectFields f = object_fields(obj);
      m.ball = SeenBall{kind == "B", polar_of(f)};
    } else if (kind == "p" || kind == "P") {
      parse_seen_player(name, obj, kind == "P", m);
    } else {
      throw Bad{"unknown see object '" + kind + "'"};
    }
  }
  return m;
}

Message parse_see_global(const SExp& msg) {
  SeeGlobalMsg m;
  m.time = integer(at(msg, 1, "time"), "time");
  for (std::size_t i = 2; i < msg.items.size(); ++i) {
    const SExp& obj = msg.items[i];
    const SExp& name = at(obj, 0, "object name");
    const std::string_view kind = name.head();
    std::vector<double> nums;
    GlobalPlayer p;
    for (std::size_t k = 1; k < obj.items.size(); ++k) {
      const SExp& e = obj.items[k];
      const std::string flag = e.is_atom() && !e.number() ? e.text : "";
      if (flag == "t") p.tackling = true;
      else if (flag == "k") p.kicking = true;
      else if (flag == "f") p.foul_charged = true;
      else if (flag == "y") p.yellow_card = true;
      else if (flag == "r") p.red_card = true;
      else nums.push_back(num(e, "global object field"));
    }
    if (kind == "g") {
      if (nums.size() != 2) throw Bad{"bad global goal"};
    } else if (kind == "b") {
      if (nums.size() != 4) throw Bad{"bad global ball"};
      m.ball_x = nums[0];
      m.ball_y = nums[1];
      m.ball_vx = nums[2];
      m.ball_vy = nums[3];
    } else if (kind == "p") {
      if (nums.size() != 6 && nums.size() != 7) throw Bad{"bad global player"};
      const SExp& team = at(name, 1, "team");
      if (!team.is_string()) throw Bad{"global player team is not quoted"};
      p.team = team.text;
      p.unum = integer(at(name, 2, "unum"), "unum");
      p.goalie = name.items.size() > 3 && name.items[3].is_atom() && name.items[3].text == "goalie";
      p.x = nums[0];
      p.y = nums[1];
      p.vx = nums[2];
      p.vy = nums[3];
      p.body = nums[4];
      p.neck = nums[5];
      if (nums.size() == 7) p.point_dir = nums[6];
      m.players.push_back(std::move(p));
    } else {
      throw Bad{"unknown global object"};
    }
  }
  return m;
}

Message parse_hear(const SExp& msg, Receiver receiver) {
  HearMsg m;
  m.time = integer(at(msg, 1, "time"), "time");
  const SExp& who = at(msg, 2, "sender");
  auto text_at = [&](std::size_t i) -> std::string {
    const SExp& e = at(msg, i, "message");
    return e.is_list() ? to_string(e) : e.text;
  };
  if (who.is_list()) {  // coach: (hear T (p "TEAM" N) "MSG")
    if (who.head() != "p") throw Bad{"unknown hear sender list"};
    m.sender = HearSender::kPlayer;
    const SExp& team = at(who, 1, "team");
    if (!team.is_string()) throw Bad{"hear team is not quoted"};
    m.team = team.text;
    m.unum = integer(at(who, 2, "unum"), "unum");
    expect_size(msg, 4, 4);
    m.text = text_at(3);
    return m;
  }
  const std::string& w = who.text;
  if (w == "referee") {
    expect_size(msg, 4, 4);
    m.sender = HearSender::kReferee;
    m.text = atom(msg.items[3], "referee message");
  } else if (w == "self") {
    expect_size(msg, 4, 4);
    m.sender = HearSender::kSelf;
    m.text = text_at(3);
  } else if (w == "coach" || w == "online_coach_left" || w == "online_coach_right") {
    expect_size(msg, 4, 4);
    m.sender = w == "coach"               ? HearSender::kCoach
               : w == "online_coach_left" ? HearSender::kOnlineCoachLeft
                                          : HearSender::kOnlineCoachRight;
    m.text = text_at(3);
  } else if (w == "our" || w == "opp") {  // partial: (hear T our UNUM) / (hear T opp)
    m.sender = w == "our" ? HearSender::kOurPlayer : HearSender::kOpponent;
    m.partial = true;
    if (w == "our") m.unum = integer(at(msg, 3, "unum"), "unum");
    expect_size(msg, w == "our" ? 4 : 3, w == "our" ? 4 : 3);
  } else if (who.number()) {  // (hear T DIR our UNUM "MSG") / (hear T DIR opp "MSG")
    m.dir = num(who, "hear direction");
    const std::string& team = atom(at(msg, 3, "team"), "team");
    if (team == "our") {
      expect_size(msg, 6, 6);
      m.sender = HearSender::kOurPlayer;
      m.unum = integer(msg.items[4], "unum");
      m.text = text_at(5);
    } else if (team == "opp") {
      expect_size(msg, 5, 5);
      m.sender = HearSender::kOpponent;
      m.text = text_at(4);
    } else {
      throw Bad{"unknown hear team '" + team + "'"};
    }
  } else {
    throw Bad{"unknown hear sender '" + w + "'"};
  }
  (void)receiver;
  return m;
}

Message parse_fullstate(const SExp& msg) {
  FullStateMsg m;
  m.time = integer(at(msg, 1, "time"), "time");
  for (std::size_t i = 2; i < msg.items.size(); ++i) {
    const SExp& f = msg.items[i];
    if (!f.is_list() || f.items.empty()) throw Bad{"bad fullstate item"};
    const std::string_view h = f.head();
    if (h == "pmode") {
      m.play_mode = mode_of(at(f, 1, "pmode"));
    } else if (h == "score") {
      m.our_score = integer(at(f, 1, "score"), "score");
      m.their_score = integer(at(f, 2, "score"), "score");
    } else if (h == "vmode" || h == "count" || h == "arm") {
      continue;  // our own state; sense_body carries it too
    } else if (f.items[0].is_list() && f.items[0].head() == "b") {
      m.ball_x = num(at(f, 1, "x"), "ball x");
      m.ball_y = num(at(f, 2, "y"), "ball y");
      m.ball_vx = num(at(f, 3, "vx"), "ball vx");
      m.ball_vy = num(at(f, 4, "vy"), "ball vy");
    } else if (f.items[0].is_list() && f.items[0].head() == "p") {
      const SExp& id = f.items[0];
      FullStatePlayer p;
      p.side = side_of(at(id, 1, "side"));
      p.unum = integer(at(id, 2, "unum"), "unum");
      std::size_t k = 3;
      if (k < id.items.size() && id.items[k].is_atom() && id.items[k].text == "g") {
        p.goalie = true;
        ++k;
      }
      p.type = integer(at(id, k, "type"), "type");
      std::vector<double> nums;
      for (std::size_t j = 1; j < f.items.size(); ++j) {
        const SExp& e = f.items[j];
        if (e.is_list_headed("stamina")) {
          p.stamina = num(at(e, 1, "stamina"), "stamina");
          p.effort = num(at(e, 2, "effort"), "effort");
          p.recovery = num(at(e, 3, "recovery"), "recovery");
          if (e.items.size() > 4) p.capacity = num(e.items[4], "capacity");
        } else if (e.is_list()) {
          continue;  // focus_point and later additions
        } else if (e.number()) {
          nums.push_back(*e.number());
        }  // trailing state letters (t k f y r)
      }
      if (nums.size() != 6 && nums.size() != 8) throw Bad{"bad fullstate player"};
      p.x = nums[0];
      p.y = nums[1];
      p.vx = nums[2];
      p.vy = nums[3];
      p.body = nums[4];
      p.neck = nums[5];
      if (nums.size() == 8) {
        p.point_dist = nums[6];
        p.point_dir = nums[7];
      }
      m.players.push_back(p);
    } else {
      throw Bad{"unknown fullstate item"};
    }
  }
  return m;
}

Message parse_score(const SExp& msg) {
  expect_size(msg, 4, 4);
  return ScoreMsg{integer(msg.items[1], "time"), integer(msg.items[2], "score"),
                  integer(msg.items[3], "score")};
}

Message dispatch(const SExp& msg, Receiver receiver) {
  const std::string_view h = msg.head();
  if (h == "sense_body") return parse_sense_body(msg);
  if (h == "see") return parse_see(msg);
  if (h == "hear") return parse_hear(msg, receiver);
  if (h == "think") {
    expect_size(msg, 1, 1);
    return ThinkMsg{};
  }
  if (h == "see_global") return parse_see_global(msg);
  if (h == "fullstate") return parse_fullstate(msg);
  if (h == "init") return parse_init(msg, receiver);
  if (h == "reconnect") return parse_reconnect(msg);
  if (h == "server_param") {
    ServerParamMsg m;
    read_param_list(msg, m.params);
    return m;
  }
  if (h == "player_param") {
    PlayerParamMsg m;
    read_param_list(msg, m.params);
    return m;
  }
  if (h == "player_type") {
    PlayerTypeMsg m;
    read_param_list(msg, m.type);
    if (!sub(msg, "id")) throw Bad{"player_type without id"};
    if (m.type.id < 0 || m.type.id > 63) throw Bad{"player type id out of range"};
    return m;
  }
  if (h == "change_player_type") return parse_change_player_type(msg);
  if (h == "ok") return OkMsg{tail_text(msg)};
  if (h == "error") return ErrorMsg{tail_text(msg)};
  if (h == "warning") return WarningMsg{tail_text(msg)};
  if (h == "score") return parse_score(msg);
  if (h == "clang") return ClangMsg{tail_text(msg)};
  throw Bad{"unknown message '" + std::string(h.substr(0, 40)) + "'"};
}

// A bounded, printable excerpt of hostile input for the warning text.
std::string excerpt(std::string_view text) {
  std::string s;
  for (char c : text.substr(0, 80)) {
    const auto uc = static_cast<unsigned char>(c);
    s += (uc >= 0x20 && uc < 0x7f) ? c : '?';
  }
  if (text.size() > 80) s += "...";
  return s;
}

}  // namespace

ParseResult parse_message(std::string_view text, Receiver receiver) {
  ParseResult r;
  const SExpResult sexp = read_sexp(text);
  if (!sexp.value) {
    r.warning = sexp.error + ": " + excerpt(text);
    return r;
  }
  try {
    r.message = dispatch(*sexp.value, receiver);
  } catch (const Bad& bad) {
    r.warning = bad.why + ": " + excerpt(text);
  }
  return r;
}

const char* kind_name(const Message& m) {
  static const char* const names[] = {
      "init",      "coach_init",       "reconnect",  "server_param", "player_param",
      "player_type", "change_player_type", "sense_body", "see",        "see_global",
      "hear",      "fullstate",        "ok",         "error",        "warning",
      "score",     "think",            "clang"};
  static_assert(std::variant_size_v<Message> == sizeof(names) / sizeof(names[0]));
  return names[m.index()];
}

}  // namespace parallax::rcss
