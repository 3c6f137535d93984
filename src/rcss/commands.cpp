#include "rcss/commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace parallax::rcss {

std::string format_number(double v, int decimals) {
  if (!std::isfinite(v)) v = 0.0;
  decimals = std::clamp(decimals, 0, 9);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0" || s.empty()) s = "0";
  return s;
}

namespace {
std::string n(double v) { return format_number(v); }
Command make(CommandKind k, std::string text) { return Command{k, std::move(text)}; }
bool say_char_ok(char c) {
  if ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) return true;
  return std::string_view("().+*/?<>_ -").find(c) != std::string_view::npos;
}
// Team names go into init unquoted; keep to what every server accepts.
std::string safe_team(std::string_view team) {
  std::string s;
  for (char c : team.substr(0, 15))
    if ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
        c == '-')
      s += c;
  return s.empty() ? "Parallax" : s;
}
}  // namespace

const char* width_name(ViewWidth w) {
  switch (w) {
    case ViewWidth::kNarrow: return "narrow";
    case ViewWidth::kNormal: return "normal";
    case ViewWidth::kWide: return "wide";
  }
  return "normal";
}

namespace cmd {
Command dash(double power) { return make(CommandKind::kDash, "(dash " + n(power) + ")"); }
Command dash(double power, double dir) {
  return make(CommandKind::kDash, "(dash " + n(power) + " " + n(dir) + ")");
}
Command dash_legs(std::optional<LegDash> left, std::optional<LegDash> right) {
  std::string s = "(dash";
  if (left) s += " (l " + n(left->power) + " " + n(left->dir) + ")";
  if (right) s += " (r " + n(right->power) + " " + n(right->dir) + ")";
  return make(CommandKind::kDash, s + ")");
}
Command turn(double moment) { return make(CommandKind::kTurn, "(turn " + n(moment) + ")"); }
Command turn_neck(double moment) {
  return make(CommandKind::kTurnNeck, "(turn_neck " + n(moment) + ")");
}
Command kick(double power, double dir) {
  return make(CommandKind::kKick, "(kick " + n(power) + " " + n(dir) + ")");
}
Command tackle(double angle) { return make(CommandKind::kTackle, "(tackle " + n(angle) + ")"); }
Command tackle(double angle, bool foul) {
  return make(CommandKind::kTackle,
              "(tackle " + n(angle) + (foul ? " on)" : " off)"));
}
Command catch_ball(double dir) { return make(CommandKind::kCatch, "(catch " + n(dir) + ")"); }
Command move(double x, double y) {
  return make(CommandKind::kMove, "(move " + n(x) + " " + n(y) + ")");
}
std::optional<Command> say(std::string_view text, std::size_t max_len) {
  if (text.empty() || text.size() > max_len) return std::nullopt;
  if (!std::all_of(text.begin(), text.end(), say_char_ok)) return std::nullopt;
  return make(CommandKind::kSay, "(say \"" + std::string(text) + "\")");
}
Command pointto(double dist, double dir) {
  return make(CommandKind::kPointTo, "(pointto " + n(dist) + " " + n(dir) + ")");
}
Command pointto_off() { return make(CommandKind::kPointTo, "(pointto off)"); }
Command attentionto(AttentionTeam team, int unum) {
  return make(CommandKind::kAttentionTo, std::string("(attentionto ") +
                                             (team == AttentionTeam::kOur ? "our " : "opp ") +
                                             std::to_string(unum) + ")");
}
Command attentionto_off() { return make(CommandKind::kAttentionTo, "(attentionto off)"); }
Command change_view(ViewWidth width) {
  return make(CommandKind::kChangeView, std::string("(change_view ") + width_name(width) + ")");
}
Command change_view(ViewWidth width, ViewQuality quality) {
  return make(CommandKind::kChangeView, std::string("(change_view ") + width_name(width) +
                                            (quality == ViewQuality::kHigh ? " high)" : " low)"));
}
Command change_focus(double dist_moment, double dir_moment) {
  return make(CommandKind::kChangeFocus,
              "(change_focus " + n(dist_moment) + " " + n(dir_moment) + ")");
}
Command ear(bool on, std::optional<EarTeam> team, std::optional<EarMode> mode) {
  std::string s = on ? "(ear (on" : "(ear (off";
  if (team) s += *team == EarTeam::kOur ? " our" : " opp";
  if (mode) s += *mode == EarMode::kPartial ? " partial" : " complete";
  return make(CommandKind::kEar, s + "))");
}
Command synch_see() { return make(CommandKind::kSynchSee, "(synch_see)"); }
Command gaussian_see() { return make(CommandKind::kGaussianSee, "(gaussian_see)"); }
Command done() { return make(CommandKind::kDone, "(done)"); }
Command bye() { return make(CommandKind::kBye, "(bye)"); }
Command score() { return make(CommandKind::kScore, "(score)"); }
Command sense_body() { return make(CommandKind::kSenseBody, "(sense_body)"); }
Command init_player(std::string_view team, int version, bool goalie) {
  return make(CommandKind::kInit, "(init " + safe_team(team) + " (version " +
                                      std::to_string(version) + ")" + (goalie ? " (goalie))" : ")"));
}
Command reconnect(std::string_view team, int unum) {
  return make(CommandKind::kReconnect,
              "(reconnect " + safe_team(team) + " " + std::to_string(unum) + ")");
}
Command init_coach(std::string_view team, int version) {
  return make(CommandKind::kInit,
              "(init " + safe_team(team) + " (version " + std::to_string(version) + "))");
}
Command coach_change_player_type(int unum, int type) {
  return make(CommandKind::kCoachChangePlayerType, "(change_player_type " + std::to_string(unum) +
                                                       " " + std::to_string(type) + ")");
}
Command coach_say_freeform(std::string_view text) {
  std::string clean;
  for (char c : text)
    if (c != '"' && static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f)
      clean += c;
  return make(CommandKind::kCoachSay, "(say (freeform \"" + clean + "\"))");
}
Command eye(bool on) { return make(CommandKind::kEye, on ? "(eye on)" : "(eye off)"); }
Command look() { return make(CommandKind::kLook, "(look)"); }
}  // namespace cmd

std::string join_commands(const std::vector<Command>& cmds) {
  std::string s, say_part;
  for (const Command& c : cmds) {
    if (c.kind == CommandKind::kSay) say_part += c.text;
    else s += c.text;
  }
  return s + say_part;
}

}  // namespace parallax::rcss
