// The chain search; see chain_search.h.
#include "tactics/chain_search.h"

#include <algorithm>
#include <chrono>
#include <queue>

namespace parallax::tactics {

namespace {

struct Node {
  OnBallAction action;
  int parent = -1;
  int depth = 1;
  int elapsed = 0;    // cycles from the decision to the end of this action
  int best_child = -1;
  double backed = 0.0;
};

bool expandable(const OnBallAction& a, double min_chance) {
  return a.kind != OnBallKind::kShot && a.kind != OnBallKind::kHold && a.next_holder >= 0 &&
         a.chance >= min_chance;
}

}  // namespace

ChainResult search_chain(const RaceField& field, const HolderState& root, const ChainOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  ChainResult res;
  std::vector<Node> nodes;
  for (auto& a : generate_actions(field, root, opt.first)) {
    Node n;
    n.elapsed = root.elapsed + a.cycles;
    n.action = std::move(a);
    nodes.push_back(std::move(n));
  }
  res.evaluated = static_cast<int>(nodes.size());
  if (nodes.empty()) return res;

  // Best-first: the outcome most worth having (chance times worth) is expanded first.
  auto key = [&](int i) { return nodes[i].action.chance * nodes[i].action.success_value; };
  auto cmp = [&](int a, int b) { return key(a) < key(b); };
  std::priority_queue<int, std::vector<int>, decltype(cmp)> open(cmp);
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
    if (opt.max_depth > 1 && expandable(nodes[static_cast<std::size_t>(i)].action, opt.min_chance)) open.push(i);
  while (!open.empty() && res.expansions < opt.max_expansions) {
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (ms > opt.time_budget_ms) break;
    const int i = open.top();
    open.pop();
    const Node parent = nodes[static_cast<std::size_t>(i)];
    HolderState s;
    s.holder = parent.action.next_holder;
    s.ball = parent.action.end;
    s.elapsed = parent.elapsed;
    s.can_dribble = true;
    s.can_hold = false;
    s.offside_x = root.offside_x;
    s.kick_accel = root.kick_accel;
    if (parent.action.kind == OnBallKind::kDribble) s.body = geom::dir_deg(parent.action.end - root.ball);
    auto children = generate_actions(field, s, opt.later);
    res.evaluated += static_cast<int>(children.size());
    ++res.expansions;
    for (auto& a : children) {
      Node n;
      n.parent = i;
      n.depth = parent.depth + 1;
      n.elapsed = parent.elapsed + a.cycles;
      n.action = std::move(a);
      nodes.push_back(std::move(n));
      const int k = static_cast<int>(nodes.size()) - 1;
      if (nodes.back().depth < opt.max_depth && expandable(nodes.back().action, opt.min_chance)) open.push(k);
    }
  }
  // Back up from the leaves (children come after their parents).
  std::vector<double> cont(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) cont[i] = nodes[i].action.success_value;
  for (int i = static_cast<int>(nodes.size()) - 1; i >= 0; --i) {
    Node& n = nodes[static_cast<std::size_t>(i)];
    const OnBallAction& a = n.action;
    n.backed = a.chance * cont[static_cast<std::size_t>(i)] + (1.0 - a.chance) * a.failure_value;
    if (n.parent >= 0) {
      Node& p = nodes[static_cast<std::size_t>(n.parent)];
      if (n.backed > cont[static_cast<std::size_t>(n.parent)]) {
        cont[static_cast<std::size_t>(n.parent)] = n.backed;
        p.best_child = i;
      }
    }
  }
  int best = -1;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    if (nodes[static_cast<std::size_t>(i)].parent >= 0) continue;
    const Node& n = nodes[static_cast<std::size_t>(i)];
    auto& kb = res.best_by_kind[static_cast<std::size_t>(n.action.kind)];
    if (n.backed > kb.value) kb = {n.action.chance, n.backed};
    if (best < 0 || n.backed > nodes[static_cast<std::size_t>(best)].backed) best = i;
  }
  res.value = nodes[static_cast<std::size_t>(best)].backed;
  for (int i = best; i >= 0; i = nodes[static_cast<std::size_t>(i)].best_child)
    res.chain.push_back(nodes[static_cast<std::size_t>(i)].action);
  return res;
}

}  // namespace parallax::tactics
