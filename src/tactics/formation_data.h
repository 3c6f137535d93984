// A formation file: the layout HELIOS base's formations and the formation editor fedit2 use
// (librcsc formation_parser_json.cpp, formation_dt.cpp / formation_static.cpp for the printing):
//   { "version" : "", "method" : "DelaunayTriangulation" | "Static",
//     "role" : [ { "number" : 1..11, "name", "type" : G|DF|MF|FW|Unknown, "side" : L|C|R,
//                  "pair" : -1..11 }, ... 11 ],
//     "data" : [ { "index" : i, "ball" : {x, y}, "1" : {x, y}, ..., "11" : {x, y} }, ... ] }
// Coordinates are our frame (our goal at x = -52.5), rounded to 0.01 m as the editor does.
// Parsed with nlohmann::json; written back in the editor's own layout, so a file that fedit2
// (or we) wrote reads and writes back byte for byte.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "geom/vec2.h"

namespace parallax::tactics {

enum class FormationMethod { kDelaunay, kStatic };
enum class RoleType { kGoalie, kDefender, kMidfielder, kForward, kUnknown };
enum class RoleSide { kLeft, kCentre, kRight };

struct FormationRole {
  std::string name;
  RoleType type = RoleType::kUnknown;
  RoleSide side = RoleSide::kCentre;
  int pair = 0;  // the mirror partner's number (0 or -1: none); the editor's, not play's
};

struct FormationSample {
  geom::Vec2 ball{0, 0};
  std::array<geom::Vec2, 11> players{};  // index unum - 1
};

struct FormationData {
  std::string version;
  FormationMethod method = FormationMethod::kDelaunay;
  std::array<FormationRole, 11> roles{};
  std::vector<FormationSample> samples;
};

// The editor's limits (librcsc formation_data.cpp): at most 128 samples, no two ball points
// within 0.5 m of each other.
constexpr std::size_t kMaxFormationSamples = 128;
constexpr double kMinSampleDistance = 0.5;

// Parses and checks a formation file's text; nullopt with `error` saying what is wrong.
std::optional<FormationData> parse_formation(const std::string& text, std::string& error);
// The file's text in the editor's layout.
std::string write_formation(const FormationData& data);

const char* to_string(RoleType t);
const char* to_string(RoleSide s);

}  // namespace parallax::tactics
