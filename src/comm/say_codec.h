// What a Parallax player says to his teammates, packed into one say of rcssserver's
// say_msg_size (10) characters: the ball (position, velocity, how sure the speaker is) with one
// player or the receiver of a pass just kicked, or three players. Values are in our own frame
// (both speakers and listeners play the same side) and are the state the listener will have at
// the cycle he hears it (the say is heard one cycle later). Resolutions: kBallStep, kVelStep,
// kPlayerStep, kPlayersStep (uniform quantisation to the nearest step).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geom/vec2.h"

namespace parallax::comm {

inline constexpr double kBallStep = 0.1;     // m
inline constexpr double kVelStep = 0.05;     // m/cycle
inline constexpr double kPlayerStep = 0.2;   // m, the player in a ball message
inline constexpr double kPlayersStep = 0.4;  // m, each player in a players message
// The speaker's 1-sigma ball error, by class.
inline constexpr double kBallSigmaClasses[4] = {0.1, 0.3, 0.8, 2.0};
// Characters of the message: those the server's quoted say accepts, less space and parentheses.
inline constexpr const char* kAlphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz.+*/?<>_-";
inline constexpr int kMessageLength = 10;

// A player named in a message: teammate or opponent by number.
struct HeardPlayer {
  bool teammate = true;
  int unum = 0;  // 1..11
  geom::Vec2 pos{0, 0};
};

struct BallReport {
  geom::Vec2 pos{0, 0}, vel{0, 0};
  int sigma_class = 0;               // index into kBallSigmaClasses
  std::optional<HeardPlayer> player;  // one player beside the ball
  int pass_receiver = 0;             // a pass was just kicked to this teammate (then no player)
};

struct PlayersReport {
  std::vector<HeardPlayer> players;  // at most 3
};

struct Message {
  std::optional<BallReport> ball;
  std::optional<PlayersReport> players;
};

// The say text (kMessageLength characters), or nothing when `max_len` (the server's
// say_msg_size) is shorter or the content is invalid (unum out of range, non-finite values).
// Values outside the pitch's range are clamped.
std::optional<std::string> encode(const BallReport& b, int max_len = kMessageLength);
std::optional<std::string> encode(const PlayersReport& p, int max_len = kMessageLength);
// Decodes a teammate's say; nothing for text that is not a Parallax message (wrong length or
// characters, a value out of range: another team's or a garbled message).
std::optional<Message> decode(const std::string& text);

// Sigma for the listener of a heard ball (speaker's class and the quantisation).
double heard_ball_sigma(int sigma_class);
// Smallest class covering a speaker's 1-sigma ball error.
int ball_sigma_class(double sigma);

}  // namespace parallax::comm
