// Checks the step model against a recorded match: for each pair of consecutive rcg states and the
// rcl commands the server received in between, the model's prediction must land inside the
// server's noise bounds. Shared by the physics_check tool and the replay test.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "replay/rcg_reader.h"
#include "replay/rcl_reader.h"

namespace parallax::physics {

// What a checked object did in the step; each object-step is counted under exactly one kind.
enum class StepKind {
  kFreeBall,        // ball nobody touched
  kKick,            // ball kicked (one or more successful kicks)
  kTackle,          // ball pushed by a successful tackle
  kDash,            // player position/velocity/body after a dash
  kTurn,            // player body after a turn (and its drift)
  kPlayerFree,      // player with no dash or turn: drift only
  kTurnNeck,        // neck after turn_neck (no noise)
  kStamina,         // stamina/effort/recovery/capacity after the step (no noise)
  kCollision,       // ball or player that collided (velocity reversed and damped)
  kCount
};
const char* kind_name(StepKind k);

struct KindStats {
  long checked = 0;
  long out_of_bounds = 0;
  double max_pos_err = 0.0;    // metres
  double max_vel_err = 0.0;    // metres/cycle
  double max_angle_err = 0.0;  // degrees
  double max_ratio = 0.0;      // largest error / allowed bound (>1 is out of bounds)
  std::string worst;           // where max_ratio happened
};

struct CheckReport {
  long step_pairs = 0;
  std::array<KindStats, static_cast<int>(StepKind::kCount)> kinds;
  std::map<std::string, long> excluded;  // reason -> object-steps skipped
  std::vector<std::string> violations;   // first few out-of-bound steps, for diagnosis

  const KindStats& operator[](StepKind k) const { return kinds[static_cast<int>(k)]; }
  long total_out_of_bounds() const;
};

CheckReport check_match(const replay::RcgLog& rcg, const std::vector<replay::RclEntry>& rcl);

// The report as the table the tool prints.
std::string format_report(const CheckReport& r);

}  // namespace parallax::physics
