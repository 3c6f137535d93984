#include "tactics/formation_data.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace parallax::tactics {

using geom::Vec2;
using nlohmann::json;

namespace {

const char* kTab = "  ";

double round_xy(double v) { return std::round(v * 100.0) / 100.0; }

std::optional<RoleType> parse_type(const std::string& s) {
  if (s == "G") return RoleType::kGoalie;
  if (s == "DF") return RoleType::kDefender;
  if (s == "MF") return RoleType::kMidfielder;
  if (s == "FW") return RoleType::kForward;
  if (s == "Unknown") return RoleType::kUnknown;
  return std::nullopt;
}

std::optional<RoleSide> parse_side(const std::string& s) {
  if (s == "L") return RoleSide::kLeft;
  if (s == "C") return RoleSide::kCentre;
  if (s == "R") return RoleSide::kRight;
  return std::nullopt;
}

// Reads {"x": .., "y": ..} at `key` of `obj`; the error names where.
bool read_point(const json& obj, const std::string& key, Vec2& out, std::string& error, const std::string& where) {
  const auto it = obj.find(key);
  if (it == obj.end() || !it->is_object()) {
    error = where + ": no \"" + key + "\"";
    return false;
  }
  const auto x = it->find("x"), y = it->find("y");
  if (x == it->end() || y == it->end() || !x->is_number() || !y->is_number()) {
    error = where + ": \"" + key + "\" needs numbers x and y";
    return false;
  }
  out = Vec2(round_xy(x->get<double>()), round_xy(y->get<double>()));
  if (!std::isfinite(out.x()) || !std::isfinite(out.y()) || std::fabs(out.x()) > 60.0 || std::fabs(out.y()) > 45.0) {
    error = where + ": \"" + key + "\" is off the pitch";
    return false;
  }
  return true;
}

// { "x" : % 6.2f, "y" : % 6.2f }, as the editor prints a point.
std::string xy_text(const Vec2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "{ \"x\" : % 6.2f, \"y\" : % 6.2f }", p.x(), p.y());
  return buf;
}

}  // namespace

const char* to_string(RoleType t) {
  switch (t) {
    case RoleType::kGoalie: return "G";
    case RoleType::kDefender: return "DF";
    case RoleType::kMidfielder: return "MF";
    case RoleType::kForward: return "FW";
    case RoleType::kUnknown: break;
  }
  return "Unknown";
}

const char* to_string(RoleSide s) {
  switch (s) {
    case RoleSide::kLeft: return "L";
    case RoleSide::kRight: return "R";
    case RoleSide::kCentre: break;
  }
  return "C";
}

std::optional<FormationData> parse_formation(const std::string& text, std::string& error) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    error = std::string("not JSON: ") + e.what();
    return std::nullopt;
  }
  if (!doc.is_object()) {
    error = "not a JSON object";
    return std::nullopt;
  }
  FormationData f;
  if (auto v = doc.find("version"); v != doc.end() && v->is_string()) f.version = v->get<std::string>();
  const auto method = doc.find("method");
  if (method == doc.end() || !method->is_string()) {
    error = "no \"method\"";
    return std::nullopt;
  }
  if (*method == "DelaunayTriangulation") {
    f.method = FormationMethod::kDelaunay;
  } else if (*method == "Static") {
    f.method = FormationMethod::kStatic;
  } else {
    error = "unknown method \"" + method->get<std::string>() + "\" (DelaunayTriangulation or Static)";
    return std::nullopt;
  }

  const auto roles = doc.find("role");
  if (roles == doc.end() || !roles->is_array()) {
    error = "no \"role\" array";
    return std::nullopt;
  }
  std::array<bool, 11> have{};
  for (const json& r : *roles) {
    const auto num = r.find("number"), name = r.find("name"), type = r.find("type"), side = r.find("side"),
               pair = r.find("pair");
    if (!r.is_object() || num == r.end() || !num->is_number_integer() || name == r.end() || !name->is_string() ||
        type == r.end() || !type->is_string() || side == r.end() || !side->is_string() || pair == r.end() ||
        !pair->is_number_integer()) {
      error = "a role needs number, name, type, side and pair";
      return std::nullopt;
    }
    const int n = num->get<int>(), p = pair->get<int>();
    const std::string where = "role " + std::to_string(n);
    if (n < 1 || n > 11 || have[static_cast<std::size_t>(n - 1)]) {
      error = where + ": number out of 1-11 or repeated";
      return std::nullopt;
    }
    const auto t = parse_type(type->get<std::string>());
    const auto s = parse_side(side->get<std::string>());
    if (!t || (*t == RoleType::kUnknown && f.method != FormationMethod::kStatic)) {
      error = where + ": type must be G, DF, MF or FW (Unknown only in a Static formation)";
      return std::nullopt;
    }
    if (!s) {
      error = where + ": side must be L, C or R";
      return std::nullopt;
    }
    if (p < -1 || p > 11) {
      error = where + ": pair out of -1-11";
      return std::nullopt;
    }
    have[static_cast<std::size_t>(n - 1)] = true;
    f.roles[static_cast<std::size_t>(n - 1)] = FormationRole{name->get<std::string>(), *t, *s, p};
  }
  for (int n = 1; n <= 11; ++n)
    if (!have[static_cast<std::size_t>(n - 1)]) {
      error = "no role for player " + std::to_string(n);
      return std::nullopt;
    }

  const auto data = doc.find("data");
  if (data == doc.end() || !data->is_array() || data->empty()) {
    error = "no \"data\" samples";
    return std::nullopt;
  }
  if (data->size() > kMaxFormationSamples) {
    error = "more than " + std::to_string(kMaxFormationSamples) + " samples";
    return std::nullopt;
  }
  for (const json& d : *data) {
    const std::string where = "sample " + std::to_string(f.samples.size());
    if (!d.is_object()) {
      error = where + ": not an object";
      return std::nullopt;
    }
    FormationSample s;
    if (!read_point(d, "ball", s.ball, error, where)) return std::nullopt;
    for (int n = 1; n <= 11; ++n)
      if (!read_point(d, std::to_string(n), s.players[static_cast<std::size_t>(n - 1)], error, where)) return std::nullopt;
    for (std::size_t i = 0; i < f.samples.size(); ++i)
      if (geom::dist(f.samples[i].ball, s.ball) < kMinSampleDistance && f.method == FormationMethod::kDelaunay) {
        error = where + ": its ball is within " + std::to_string(kMinSampleDistance).substr(0, 3) + " m of sample " +
                std::to_string(i) + "'s";
        return std::nullopt;
      }
    f.samples.push_back(s);
  }
  return f;
}

std::string write_formation(const FormationData& f) {
  std::ostringstream os;
  os << "{\n";
  os << kTab << "\"version\" : \"" << f.version << "\",\n";
  os << kTab << "\"method\" : \"" << (f.method == FormationMethod::kStatic ? "Static" : "DelaunayTriangulation") << "\",\n";
  os << kTab << "\"role\" : [\n";
  for (std::size_t i = 0; i < 11; ++i) {
    const FormationRole& r = f.roles[i];
    if (i != 0) os << ",\n";
    os << kTab << kTab << "{\n"
       << kTab << kTab << kTab << " \"number\" : " << i + 1 << ",\n"
       << kTab << kTab << kTab << " \"name\" : \"" << r.name << "\",\n"
       << kTab << kTab << kTab << " \"type\" : \"" << to_string(r.type) << "\",\n"
       << kTab << kTab << kTab << " \"side\" : \"" << to_string(r.side) << "\",\n"
       << kTab << kTab << kTab << " \"pair\" : " << r.pair << '\n'
       << kTab << kTab << "}";
  }
  os << '\n' << kTab << "],\n";
  os << kTab << "\"data\" : [\n";
  // The two methods' printers differ in small ways (formation_dt.cpp, formation_static.cpp);
  // both are kept so that either kind of file writes back as the editor wrote it.
  const bool is_static = f.method == FormationMethod::kStatic;
  for (std::size_t idx = 0; idx < f.samples.size(); ++idx) {
    const FormationSample& s = f.samples[idx];
    if (idx != 0) os << ",\n";
    os << kTab << kTab << "{\n";
    os << kTab << kTab << kTab << "\"index\" : " << idx << ",\n";
    os << kTab << kTab << kTab << "\"ball\" : " << xy_text(is_static ? Vec2(0, 0) : s.ball);
    for (int n = 1; n <= 11; ++n) {
      os << ",\n" << kTab << kTab << kTab << (n <= 9 ? "   \"" : "  \"") << n << "\" : "
         << xy_text(s.players[static_cast<std::size_t>(n - 1)]);
    }
    if (is_static) {
      os << kTab << kTab << '}';
    } else {
      os << '\n' << kTab << kTab << '}';
    }
    if (is_static) break;  // a Static formation has one sample
  }
  os << '\n' << kTab << "]\n";
  os << "}\n";
  return os.str();
}

}  // namespace parallax::tactics
