// The replay loop: one world model per observer and estimator, fed every recorded message in
// order (and the commands the rcl says it sent); after the last message of each play-on cycle
// its estimates are compared with the show of that cycle.
#include "replay/denoise_replay.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "comm/hearing.h"
#include "rcss/commands.h"
#include "rcss/parser.h"
#include "replay/gz_line_reader.h"
#include "replay/rcg_reader.h"
#include "replay/rcl_reader.h"
#include "world/reference.h"
#include "world/world_model.h"

namespace parallax::replay {

namespace fs = std::filesystem;
using geom::Vec2;

ErrorStats summarize(std::vector<float> e) {
  ErrorStats s;
  s.n = static_cast<long>(e.size());
  if (e.empty()) return s;
  double sum = 0;
  long over = 0;
  for (float v : e) sum += v, over += v > 5.0f;
  s.mean = sum / e.size();
  s.over5 = static_cast<double>(over) / e.size();
  auto at = [&](double q) {
    const std::size_t k = std::min(e.size() - 1, static_cast<std::size_t>(q * (e.size() - 1) + 0.5));
    std::nth_element(e.begin(), e.begin() + k, e.end());
    return static_cast<double>(e[k]);
  };
  s.median = at(0.5);
  s.p90 = at(0.9);
  return s;
}

void ClassErrors::append(const ClassErrors& o) {
  auto cat = [](std::vector<float>& a, const std::vector<float>& b) { a.insert(a.end(), b.begin(), b.end()); };
  cat(seen, o.seen);
  cat(all, o.all);
  cat(recent, o.recent);
  for (int i = 0; i < 4; ++i) cat(seen_bands[i], o.seen_bands[i]);
  expected += o.expected;
}

void EstimatorErrors::append(const EstimatorErrors& o) {
  for (int i = 0; i < kClassCount; ++i) classes[i].append(o.classes[i]);
}

const char* estimator_name(world::Estimator e) {
  return e == world::Estimator::kBaseline ? "baseline" : "denoiser";
}

namespace {

struct Observer {
  fs::path ocl;
  char side = 'l';
  int unum = 0;
  std::string team;
};

std::optional<fs::path> find_file(const fs::path& dir, const std::string& base) {
  for (const auto& name : {base + ".gz", base})
    if (fs::exists(dir / name)) return dir / name;
  return std::nullopt;
}

std::vector<Observer> find_observers(const fs::path& dir, const ReplayOptions& opt) {
  std::vector<Observer> out;
  for (const auto& side : opt.sides) {
    const fs::path d = dir / side;
    if (!fs::is_directory(d)) continue;
    std::vector<Observer> mine;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string name = e.path().filename().string();
      const auto dot = name.find(".ocl");
      const auto dash = name.rfind('-', dot);
      if (dot == std::string::npos || dash == std::string::npos) continue;
      const std::string num = name.substr(dash + 1, dot - dash - 1);
      if (num.empty() || !std::all_of(num.begin(), num.end(), ::isdigit)) continue;  // coach
      mine.push_back({e.path(), side == "left" ? 'l' : 'r', std::stoi(num), name.substr(0, dash)});
    }
    std::sort(mine.begin(), mine.end(), [](const Observer& a, const Observer& b) { return a.unum < b.unum; });
    if (static_cast<int>(mine.size()) > opt.max_players_per_side) mine.resize(opt.max_players_per_side);
    out.insert(out.end(), mine.begin(), mine.end());
  }
  return out;
}

// Commands of one player keyed by (time, stoppage), as the live player would report them.
using CommandLog = std::map<std::pair<int, int>, std::vector<rcss::Command>>;

std::vector<rcss::Command> to_commands(const std::vector<rcss::SExp>& cmds) {
  std::vector<rcss::Command> out;
  for (const auto& c : cmds) {
    const std::string_view h = c.head();
    if (h == "turn") {
      if (auto m = command_number(c, 0)) out.push_back(rcss::cmd::turn(*m));
    } else if (h == "turn_neck") {
      if (auto m = command_number(c, 0)) out.push_back(rcss::cmd::turn_neck(*m));
    } else if (h == "kick") {
      const auto p = command_number(c, 0), d = command_number(c, 1);
      if (p && d) out.push_back(rcss::cmd::kick(*p, *d));
    } else if (h == "dash") {
      if (auto p = command_number(c, 0)) out.push_back(rcss::cmd::dash(*p, command_number(c, 1).value_or(0)));
    }
  }
  return out;
}

struct Truth {
  std::map<int, const RcgShow*> play_on;  // time -> the last show of that time, play-on only
};

int band_of(double d) { return d < 10 ? 0 : d < 20 ? 1 : d < 40 ? 2 : 3; }

struct Job {
  const Observer* obs;
  world::Estimator est;
  EstimatorErrors errors;
  std::string dump;
};

void run_job(Job& job, const Truth& truth, const CommandLog* commands, bool want_dump, bool hear_says) {
  const Observer& o = *job.obs;
  world::WorldModelConfig cfg;
  cfg.estimator = job.est;
  world::WorldModel wm(o.team, cfg);
  GzLineReader in(o.ocl.string());
  if (!in.is_open()) return;
  const double flip = o.side == 'r' ? -1.0 : 1.0;
  const int self_index = RcgShow::index(o.side, o.unum);
  const char other = o.side == 'l' ? 'r' : 'l';
  std::ostringstream dump;
  dump << std::fixed << std::setprecision(3);

  // Per-object sighting history: last time seen (index 0 ball, 1..11 mates, 12..22 opponents).
  std::array<int, 23> last_seen;
  last_seen.fill(-1000);
  std::array<bool, 23> seen_now{};
  bool self_seen_now = false;
  int cur_time = -1, occurrence = 0;
  bool have_cycle = false;

  auto score = [&](int t) {
    const auto it = truth.play_on.find(t);
    if (it == truth.play_on.end()) return;
    // The referee's call that ends play arrives with the last play-on show's time (the ball is
    // out in the show, already placed for the restart in the player's model): that cycle is
    // not play-on for the player, and is not scored.
    if (wm.game().play_mode().kind != rcss::PlayModeKind::kPlayOn) return;
    const RcgShow& show = *it->second;
    const RcgPlayer& me = show.players[self_index];
    if (!me.enabled()) return;
    auto add = [&](int cls, int obj, const Vec2& est_own, const Vec2& true_pos, const char* name, int num) {
      const Vec2 est = est_own * flip;
      const float err = static_cast<float>((est - true_pos).norm());
      if (!std::isfinite(err)) return;
      ClassErrors& c = job.errors.classes[cls];
      c.all.push_back(err);
      const bool seen = cls == 0 ? self_seen_now : seen_now[obj];
      if (seen) {
        c.seen.push_back(err);
        c.seen_bands[band_of((true_pos - me.pos).norm())].push_back(err);
      } else if (cls != 0 && t - last_seen[obj] >= 1 && t - last_seen[obj] <= 3) {
        c.recent.push_back(err);
      }
      if (want_dump && name) {
        dump << o.side << ',' << o.unum << ',' << t << ',' << estimator_name(job.est) << ',' << name;
        if (num) dump << num;
        dump << ',' << est.x() << ',' << est.y() << '\n';
      }
    };
    // What there was to estimate this cycle.
    job.errors.classes[0].expected += 1;
    job.errors.classes[1].expected += 1;
    for (int u = 1; u <= 11; ++u) {
      const RcgPlayer& mate = show.players[RcgShow::index(o.side, u)];
      const RcgPlayer& opp = show.players[RcgShow::index(other, u)];
      if (u != o.unum && mate.enabled()) job.errors.classes[2].expected += 1;
      if (!opp.enabled()) continue;
      job.errors.classes[3].expected += 1;
      if ((opp.pos - show.ball.pos).norm() < world::kNearBallRange) job.errors.classes[4].expected += 1;
    }
    if (wm.self().localized) add(0, 0, wm.self().pos, me.pos, "self", 0);
    if (wm.ball().known()) add(1, 0, wm.ball().pos, show.ball.pos, "ball", 0);
    for (const auto& p : wm.teammates()) {
      if (p.unum < 1 || p.unum > 11 || p.unum == o.unum) continue;
      const RcgPlayer& tp = show.players[RcgShow::index(o.side, p.unum)];
      if (tp.enabled()) add(2, p.unum, p.pos, tp.pos, "t", p.unum);
    }
    for (const auto& p : wm.opponents()) {
      if (p.unum < 1 || p.unum > 11) continue;
      const RcgPlayer& tp = show.players[RcgShow::index(other, p.unum)];
      if (!tp.enabled()) continue;
      add(3, 11 + p.unum, p.pos, tp.pos, "o", p.unum);
      if ((tp.pos - show.ball.pos).norm() < world::kNearBallRange) add(4, 11 + p.unum, p.pos, tp.pos, nullptr, p.unum);
    }
  };

  std::string line;
  while (in.next(line)) {
    const auto parsed = rcss::parse_message(line);
    if (!parsed.message) continue;
    const rcss::Message& msg = *parsed.message;
    if (const auto* sb = std::get_if<rcss::SenseBodyMsg>(&msg)) {
      if (have_cycle) {
        // The previous cycle is complete: score it if time moves on, then hand over its commands.
        if (sb->time != cur_time) score(cur_time);
        if (commands) {
          const auto c = commands->find({cur_time, occurrence});
          wm.on_commands_sent(c != commands->end() ? c->second : std::vector<rcss::Command>{});
        }
      }
      occurrence = sb->time == cur_time ? occurrence + 1 : 0;
      cur_time = sb->time;
      have_cycle = true;
      seen_now.fill(false);
      self_seen_now = false;
    } else if (const auto* see = std::get_if<rcss::SeeMsg>(&msg)) {
      self_seen_now = !see->landmarks.empty();
      if (see->ball) seen_now[0] = true, last_seen[0] = see->time;
      for (const auto& p : see->players) {
        if (!p.team || !p.unum || *p.unum < 1 || *p.unum > 11) continue;
        const int idx = (*p.team == o.team ? 0 : 11) + *p.unum;
        seen_now[idx] = true;
        last_seen[idx] = see->time;
      }
    }
    wm.on_message(msg);
    // What teammates said reaches the world model as in the live player (agent/player_agent).
    if (hear_says)
      if (const auto* h = std::get_if<rcss::HearMsg>(&msg)) comm::apply_heard(*h, wm);
  }
  if (have_cycle) score(cur_time);
  job.dump = dump.str();
}

}  // namespace

ReplayReport replay_match(const std::string& match_dir, const ReplayOptions& opt) {
  const fs::path dir(match_dir);
  const auto rcg_path = find_file(dir, "match.rcg");
  if (!rcg_path) throw std::runtime_error("no match.rcg(.gz) in " + match_dir);
  std::string err;
  const auto log = read_rcg(rcg_path->string(), &err);
  if (!log) throw std::runtime_error("cannot read " + rcg_path->string() + ": " + err);
  Truth truth;
  for (const auto& s : log->shows) {
    if (s.playmode.kind == rcss::PlayModeKind::kPlayOn) truth.play_on[s.time] = &s;
    else truth.play_on.erase(s.time);
  }
  // Commands per player from the rcl, when there is one.
  std::map<std::pair<std::string, int>, CommandLog> commands;
  if (opt.use_commands) {
    if (const auto rcl_path = find_file(dir, "match.rcl")) {
      if (const auto rcl = read_rcl(rcl_path->string())) {
        for (const auto& e : *rcl) {
          if (e.source != RclEntry::Source::kPlayer) continue;
          auto& v = commands[{e.team, e.unum}][{e.time, e.stoppage}];
          const auto c = to_commands(e.commands);
          v.insert(v.end(), c.begin(), c.end());
        }
      }
    }
  }
  const auto observers = find_observers(dir, opt);
  std::vector<Job> jobs;
  for (const auto& o : observers)
    for (const auto e : opt.estimators) jobs.push_back(Job{&o, e, {}, {}});
  std::atomic<std::size_t> next{0};
  const bool want_dump = !opt.dump_path.empty();
  auto worker = [&] {
    for (std::size_t i; (i = next++) < jobs.size();) {
      const auto it = commands.find({jobs[i].obs->team, jobs[i].obs->unum});
      run_job(jobs[i], truth, it == commands.end() ? nullptr : &it->second, want_dump, opt.hear_says);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, opt.threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  ReplayReport r;
  r.cycles = static_cast<long>(truth.play_on.size());
  r.observers = static_cast<int>(observers.size());
  for (const auto e : opt.estimators) r.estimators[estimator_name(e)];
  std::ofstream dump;
  if (want_dump) dump.open(opt.dump_path);
  for (auto& j : jobs) {
    r.estimators[estimator_name(j.est)].append(j.errors);
    if (want_dump) dump << j.dump;
  }
  return r;
}

void print_table(const ReplayReport& r, std::ostream& out) {
  out << "play-on cycles: " << r.cycles << ", observers: " << r.observers << "\n";
  out << std::fixed << std::setprecision(3);
  out << std::left << std::setw(10) << "estimator" << std::setw(11) << "class" << std::right
      << std::setw(9) << "seen n" << std::setw(8) << "mean" << std::setw(8) << "median" << std::setw(8)
      << "p90" << std::setw(8) << "recent" << std::setw(8) << "all" << std::setw(8) << ">5m" << std::setw(8) << "known";
  for (const char* b : kBandNames) out << std::setw(8) << b;
  out << "\n";
  for (const auto& [name, est] : r.estimators) {
    for (int c = 0; c < kClassCount; ++c) {
      const ClassErrors& e = est.classes[c];
      const ErrorStats s = summarize(e.seen);
      const ErrorStats all = summarize(e.all);
      out << std::left << std::setw(10) << name << std::setw(11) << kClassNames[c] << std::right
          << std::setw(9) << s.n << std::setw(8) << s.mean << std::setw(8) << s.median << std::setw(8)
          << s.p90 << std::setw(8) << summarize(e.recent).mean << std::setw(8) << all.mean << std::setw(7) << 100.0 * all.over5 << "%" << std::setw(8)
          << (e.expected > 0 ? 100.0 * static_cast<double>(e.all.size()) / static_cast<double>(e.expected) : 0.0) << "%";
      for (int b = 0; b < 4; ++b) out << std::setw(8) << summarize(e.seen_bands[b]).mean;
      out << "\n";
    }
  }
  out << "(metres; seen = seen that cycle, recent = 1-3 cycles after a sighting, >5m = share of all\n"
         " cycles more than 5 m off, known = share of object-cycles with an estimate (\"all\" is over\n"
         " those), bands = seen by distance; near_ball = opponents within 20 m of the ball)\n";
}

namespace {
void json_stats(std::ostream& out, const std::vector<float>& v) {
  const ErrorStats s = summarize(v);
  out << "{\"n\": " << s.n << ", \"mean\": " << s.mean << ", \"median\": " << s.median
      << ", \"p90\": " << s.p90 << ", \"over5\": " << s.over5 << "}";
}
}  // namespace

void write_json(const ReplayReport& r, std::ostream& out) {
  out << std::setprecision(6);
  out << "{\"cycles\": " << r.cycles << ", \"observers\": " << r.observers << ", \"estimators\": {";
  bool first_e = true;
  for (const auto& [name, est] : r.estimators) {
    out << (first_e ? "" : ", ") << "\"" << name << "\": {";
    first_e = false;
    for (int c = 0; c < kClassCount; ++c) {
      const ClassErrors& e = est.classes[c];
      out << (c ? ", " : "") << "\"" << kClassNames[c] << "\": {\"seen\": ";
      json_stats(out, e.seen);
      out << ", \"all\": ";
      json_stats(out, e.all);
      out << ", \"expected\": " << e.expected;
      out << ", \"recent\": ";
      json_stats(out, e.recent);
      out << ", \"seen_bands\": {";
      for (int b = 0; b < 4; ++b) {
        out << (b ? ", " : "") << "\"" << kBandNames[b] << "\": ";
        json_stats(out, e.seen_bands[b]);
      }
      out << "}}";
    }
    out << "}";
  }
  out << "}}\n";
}

}  // namespace parallax::replay
