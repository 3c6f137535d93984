#include "agent/cli_options.h"

#include <boost/program_options.hpp>
#include <fstream>
#include <sstream>

namespace parallax::agent {

namespace po = boost::program_options;

namespace {

void add_common(po::options_description& d, SessionConfig& s, std::string& team, int& version,
                std::string& record, std::string& config, int default_port) {
  d.add_options()
      ("help", "print this help and exit")
      ("config", po::value(&config), "read options from this file (command line wins)")
      ("host", po::value(&s.host)->default_value("127.0.0.1"), "rcssserver host")
      ("port", po::value(&s.port)->default_value(default_port), "rcssserver port")
      ("team", po::value(&team)->default_value("Parallax"), "team name (at most 15 of [A-Za-z0-9_-])")
      ("version", po::value(&version)->default_value(18), "protocol version, 18 or 19")
      ("server-timeout", po::value(&s.server_timeout_s)->default_value(5.0),
       "seconds without a server message before exiting")
      ("record", po::value(&record), "record every received message to DIR/TEAM-N.ocl");
}

// Parses args, then the config file if one was named; returns an error text or "".
std::string run_parser(const std::vector<std::string>& args, const po::options_description& d,
                       const std::string& config_path_ref, std::string& help_out) {
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(d).run(), vm);
    if (vm.count("help")) {
      std::ostringstream os;
      os << d;
      help_out = os.str();
      return "";
    }
    if (vm.count("config")) {
      const std::string path = vm["config"].as<std::string>();
      std::ifstream in(path);
      if (!in) return "cannot read config file " + path;
      po::store(po::parse_config_file(in, d), vm);  // values already set keep precedence
    }
    po::notify(vm);
  } catch (const po::error& e) {
    return e.what();
  }
  (void)config_path_ref;
  return "";
}

std::string check_common(const SessionConfig& s, int version, const std::string& team) {
  if (version < 1 || version > 19) return "--version must be between 1 and 19";
  if (s.port <= 0 || s.port > 65535) return "--port must be a UDP port";
  if (team.empty() || team.size() > 15) return "--team must have 1 to 15 characters";
  for (char c : team)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
          c == '-'))
      return "--team may only use [A-Za-z0-9_-]";
  if (s.server_timeout_s <= 0) return "--server-timeout must be positive";
  return "";
}

}  // namespace

ParsedOptions parse_player_options(const std::vector<std::string>& args) {
  ParsedOptions out;
  PlayerOptions o;
  std::string config;
  po::options_description d("parallax_player options");
  add_common(d, o.session, o.team, o.version, o.record_dir, config, 6000);
  d.add_options()
      ("goalie", po::bool_switch(&o.goalie), "connect as the goalie")
      ("reconnect", po::value(&o.reconnect_unum)->default_value(0),
       "reconnect as this uniform number instead of a new init")
      ("formation", po::value(&o.formation_dir), "formation directory: one file per situation (formation.h; default: the built-in formations)")
      ("estimator", po::value(&o.estimator)->default_value("denoiser"),
       "world-model estimator: denoiser or baseline")
      ("say", po::value(&o.say)->default_value(true),
       "say the ball and players to teammates and use what they say (true or false)")
      ("gaussian-see", po::value(&o.gaussian_see)->default_value(false)->implicit_value(true),
       "ask the server (v19) for gaussian distance noise instead of quantised distances; the world "
       "model switches on the server's (ok gaussian_see) (true or false; alone: true)")
      ("see-wait-ms", po::value(&o.clock.see_wait_ms)->default_value(40),
       "real time: longest wait for a see that is due this cycle")
      ("hear-wait-ms", po::value(&o.clock.hear_wait_ms)->default_value(5),
       "real time: wait after sense_body when no see is due")
      ("verbose", po::bool_switch(&o.verbose), "log connection events");
  out.error = run_parser(args, d, config, out.help);
  if (!out.help.empty() || !out.error.empty()) return out;
  o.session.who = o.team + " player";
  out.error = check_common(o.session, o.version, o.team);
  if (out.error.empty() && o.estimator != "denoiser" && o.estimator != "baseline")
    out.error = "--estimator must be denoiser or baseline";
  if (out.error.empty()) out.player = o;
  return out;
}

ParsedOptions parse_coach_options(const std::vector<std::string>& args) {
  ParsedOptions out;
  CoachOptions o;
  std::string config;
  po::options_description d("parallax_coach options");
  add_common(d, o.session, o.team, o.version, o.record_dir, config, 6002);
  d.add_options()("formation", po::value(&o.formation_dir),
                  "formation directory whose roles the type choice serves (default: the built-in formations)");
  out.error = run_parser(args, d, config, out.help);
  if (!out.help.empty() || !out.error.empty()) return out;
  o.session.who = o.team + " coach";
  out.error = check_common(o.session, o.version, o.team);
  if (out.error.empty()) out.coach = o;
  return out;
}

}  // namespace parallax::agent
