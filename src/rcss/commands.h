// Builders for every command a player or online coach sends. Numbers are printed the way the
// server's lexer accepts them: never "10.", "nan" or "inf".
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rcss/messages.h"

namespace parallax::rcss {

enum class CommandKind {
  kDash, kTurn, kKick, kTackle, kCatch, kMove,  // body ("main") commands: one per cycle
  kTurnNeck, kSay, kPointTo, kAttentionTo, kChangeView, kChangeFocus, kEar,
  kSynchSee, kGaussianSee, kDone, kBye, kInit, kReconnect, kScore, kSenseBody,
  kCoachChangePlayerType, kCoachSay, kEye, kLook,
};

struct Command {
  CommandKind kind;
  std::string text;

  bool is_body() const { return kind <= CommandKind::kMove; }
};

// A number as text: at most `decimals` decimals, trailing zeros removed, "-0" printed as "0",
// non-finite values as "0".
std::string format_number(double v, int decimals = 4);

namespace cmd {
Command dash(double power);
Command dash(double power, double dir);
struct LegDash {
  double power, dir;
};
Command dash_legs(std::optional<LegDash> left, std::optional<LegDash> right);
Command turn(double moment);
Command turn_neck(double moment);
Command kick(double power, double dir);
Command tackle(double angle);
Command tackle(double angle, bool foul);
Command catch_ball(double dir);
Command move(double x, double y);
// Quoted say. Returns nullopt when the text is longer than max_len or has characters the server
// drops ([0-9A-Za-z().+*/?<>_ -] only), since the server would drop it silently.
std::optional<Command> say(std::string_view text, std::size_t max_len = 10);
Command pointto(double dist, double dir);
Command pointto_off();
enum class AttentionTeam { kOur, kOpp };
Command attentionto(AttentionTeam team, int unum);
Command attentionto_off();
Command change_view(ViewWidth width);
Command change_view(ViewWidth width, ViewQuality quality);
Command change_focus(double dist_moment, double dir_moment);
enum class EarTeam { kOur, kOpp };
enum class EarMode { kPartial, kComplete };
Command ear(bool on, std::optional<EarTeam> team = std::nullopt,
            std::optional<EarMode> mode = std::nullopt);
Command synch_see();
// v19: gaussian distance noise instead of the quantisation for every later see (any protocol
// version; cannot be undone). The server answers (ok gaussian_see).
Command gaussian_see();
Command done();
Command bye();
Command score();
Command sense_body();
Command init_player(std::string_view team, int version, bool goalie);
Command reconnect(std::string_view team, int unum);
// Online coach.
Command init_coach(std::string_view team, int version);
Command coach_change_player_type(int unum, int type);
Command coach_say_freeform(std::string_view text);
Command eye(bool on);
Command look();
}  // namespace cmd

// Joins commands into one datagram (without the trailing NUL; the network layer adds it).
// Quoted say is safe anywhere, but it is still put last in case a peer mis-parses it.
std::string join_commands(const std::vector<Command>& cmds);

const char* width_name(ViewWidth w);

}  // namespace parallax::rcss
