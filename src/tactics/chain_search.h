// Best-first search over chains of on-ball actions: the first action's candidates are all
// evaluated; the most promising outcomes (a teammate or we ourselves with the ball, by chance
// times worth) are expanded with the next holder's own candidates, up to a depth and within a
// node and time budget. Values are backed up from the leaves: a kept ball is worth the best of
// keeping it and its best next action, so each first action is judged by what it leads to.
#pragma once

#include <array>
#include <vector>

#include "tactics/on_ball_actions.h"

namespace parallax::tactics {

struct ChainOptions {
  int max_depth = 2;            // actions in a chain
  int max_expansions = 20;      // states expanded after the first level
  double time_budget_ms = 2.5;  // stop expanding once the search has run this long
  double min_chance = 0.5;      // outcomes less likely than this are not expanded
  ActionOptions first;          // the candidates of the first action
  ActionOptions later;          // of the later ones (fewer)
  ChainOptions() {
    later.lead = false;
    later.through = false;
    later.space = false;
    later.hold = false;
    later.dribble_dirs = 4;
  }
};

struct ChainResult {
  std::vector<OnBallAction> chain;  // the best first action and what it leads to; empty: none
  double value = -1e9;              // the first action's backed-up value
  int evaluated = 0;                // actions simulated
  int expansions = 0;               // states expanded beyond the first level
  // The best first action of each kind (by backed-up value; `chance` < 0: none of that kind), for
  // the decision log: what a weak choice was chosen over.
  struct KindBest {
    double chance = -1.0, value = -1e9;
  };
  std::array<KindBest, kOnBallKinds> best_by_kind{};
};

ChainResult search_chain(const RaceField& field, const HolderState& root, const ChainOptions& opt = {});

}  // namespace parallax::tactics
