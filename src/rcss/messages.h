// Typed values for every message a player or online coach receives from rcssserver 18/19.
// The parser (parser.h) produces them; nothing here knows about sockets.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "rcss/params.h"
#include "rcss/play_mode.h"

namespace parallax::rcss {

struct InitMsg {  // (init SIDE UNUM PLAYMODE)
  Side side = Side::kLeft;
  int unum = 0;
  PlayMode play_mode;
};

struct CoachInitMsg {  // (init SIDE ok)
  Side side = Side::kLeft;
};

struct ReconnectMsg {  // (reconnect SIDE PLAYMODE)
  Side side = Side::kLeft;
  PlayMode play_mode;
};

struct ServerParamMsg {
  ServerParams params;
};
struct PlayerParamMsg {
  PlayerParams params;
};
struct PlayerTypeMsg {
  PlayerType type;
};

// (change_player_type UNUM TYPE) for teammates, (change_player_type UNUM) for opponents,
// (change_player_type l|r UNUM goalie) when a coach turns a player into the goalie.
struct ChangePlayerTypeMsg {
  int unum = 0;
  std::optional<int> type;
  std::optional<Side> side;
  bool goalie = false;
};

enum class ViewWidth { kNarrow, kNormal, kWide };
enum class ViewQuality { kHigh, kLow };

struct SenseBodyMsg {
  int time = 0;
  ViewQuality view_quality = ViewQuality::kHigh;
  ViewWidth view_width = ViewWidth::kNormal;
  double stamina = 0, effort = 0, capacity = 0;
  double speed_amount = 0, speed_dir = 0;  // dir relative to the head, truncated
  double head_angle = 0;                   // neck relative to the body, truncated
  int kick_count = 0, dash_count = 0, turn_count = 0, say_count = 0, turn_neck_count = 0;
  int catch_count = 0, move_count = 0, change_view_count = 0, change_focus_count = 0;
  struct Arm {
    int movable = 0, expires = 0;
    double target_dist = 0, target_dir = 0;
    int count = 0;
  } arm;
  struct Focus {  // attentionto target
    std::optional<Side> side;
    int unum = 0;
    int count = 0;
  } focus;
  struct Tackle {
    int expires = 0, count = 0;
  } tackle;
  struct Collision {
    bool ball = false, player = false, post = false;
  } collision;
  struct Foul {
    int charged = 0;
    enum class Card { kNone, kYellow, kRed } card = Card::kNone;
  } foul;
  double focus_point_dist = 0, focus_point_dir = 0;  // v18 change_focus state, dir rel. to neck
};

// A relative observation: distance and direction from the observer's head.
struct Polar {
  double dist = 0, dir = 0;
  std::optional<double> dist_chg, dir_chg;
};

struct SeenLandmark {
  std::optional<int> index;  // into landmarks.h; none for a close (F)/(G) sighting
  bool goal = false;         // (g ..) or (G)
  Polar rel;
};

struct SeenLine {
  char which = 'l';  // l, r, t, b
  double dist = 0, dir = 0;
};

struct SeenBall {
  bool close = false;  // (B): within visible_distance but outside the view cone
  Polar rel;
};

struct SeenPlayer {
  std::optional<std::string> team;  // absent for (p) / (P)
  std::optional<int> unum;
  bool goalie = false;
  bool close = false;  // (P)
  Polar rel;
  std::optional<double> body_dir, head_dir, point_dir;  // relative to the observer's head
  bool tackling = false, kicking = false;
};

struct SeeMsg {
  int time = 0;
  std::vector<SeenLandmark> landmarks;
  std::vector<SeenLine> lines;
  std::optional<SeenBall> ball;
  std::vector<SeenPlayer> players;
};

// The online coach's noiseless global view: (see_global T ((g r) X Y) ((b) X Y VX VY) ...)
struct GlobalPlayer {
  std::string team;
  int unum = 0;
  bool goalie = false;
  double x = 0, y = 0, vx = 0, vy = 0, body = 0, neck = 0;
  std::optional<double> point_dir;
  bool tackling = false, kicking = false, foul_charged = false;
  bool yellow_card = false, red_card = false;
};
struct SeeGlobalMsg {
  int time = 0;
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  std::vector<GlobalPlayer> players;
};

enum class HearSender {
  kReferee,
  kSelf,
  kOurPlayer,
  kOpponent,
  kCoach,           // trainer
  kOnlineCoachLeft,
  kOnlineCoachRight,
  kPlayer,          // what an online coach hears: (hear T (p "TEAM" N) "MSG")
};

struct HearMsg {
  int time = 0;
  HearSender sender = HearSender::kReferee;
  std::optional<double> dir;      // relative to the body, truncated (players only)
  std::optional<int> unum;        // teammates and coach-heard players
  std::optional<std::string> team;
  bool partial = false;           // (hear T our UNUM) without message
  std::string text;               // message, referee word or clang text
};

struct FullStatePlayer {
  Side side = Side::kLeft;
  int unum = 0;
  bool goalie = false;
  int type = 0;
  double x = 0, y = 0, vx = 0, vy = 0, body = 0, neck = 0;
  std::optional<double> point_dist, point_dir;
  double stamina = 0, effort = 0, recovery = 0, capacity = 0;
};
struct FullStateMsg {
  int time = 0;
  PlayMode play_mode;
  int our_score = 0, their_score = 0;
  double ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
  std::vector<FullStatePlayer> players;
};

struct OkMsg {
  std::string text;  // everything after "ok", e.g. "synch_see", "change_player_type 1 0"
};
struct ErrorMsg {
  std::string text;
};
struct WarningMsg {
  std::string text;
};
struct ScoreMsg {
  int time = 0, ours = 0, theirs = 0;
};
struct ThinkMsg {};
struct ClangMsg {  // the coach's clang version notices; kept as text
  std::string text;
};

using Message =
    std::variant<InitMsg, CoachInitMsg, ReconnectMsg, ServerParamMsg, PlayerParamMsg,
                 PlayerTypeMsg, ChangePlayerTypeMsg, SenseBodyMsg, SeeMsg, SeeGlobalMsg, HearMsg,
                 FullStateMsg, OkMsg, ErrorMsg, WarningMsg, ScoreMsg, ThinkMsg, ClangMsg>;

// A short name of the message's kind, for logs and statistics.
const char* kind_name(const Message& m);

}  // namespace parallax::rcss
