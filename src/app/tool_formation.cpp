// parallax_formation: Parallax's formation files (formation.h, formation_data.h).
//   parallax_formation write DIR    writes the built-in formations, one file per situation
//   parallax_formation check DIR    loads DIR's files as the player does; exit 1 when one is bad
//   parallax_formation show FILE X Y  the 11 positions FILE gives for a ball at (X, Y)
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "tactics/formation.h"

using namespace parallax::tactics;

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "write" && argc == 3) {
    for (int s = 0; s < static_cast<int>(Shape::kCount); ++s) {
      const std::string path = std::string(argv[2]) + "/" + file_name(static_cast<Shape>(s));
      std::ofstream out(path);
      out << write_formation(builtin_formation_data(static_cast<Shape>(s)));
      if (!out) {
        std::cerr << "error: cannot write " << path << "\n";
        return 1;
      }
    }
    return 0;
  }
  if (what == "check" && argc == 3) {
    std::string error;
    if (!FormationSet::load_dir(argv[2], error)) {
      std::cerr << "error: " << error << "\n";
      return 1;
    }
    std::cout << argv[2] << ": every formation loads\n";
    return 0;
  }
  if (what == "show" && argc == 5) {
    std::string error;
    const auto f = Formation::load(argv[2], error);
    if (!f) {
      std::cerr << "error: " << argv[2] << ": " << error << "\n";
      return 1;
    }
    const parallax::geom::Vec2 ball(std::atof(argv[3]), std::atof(argv[4]));
    for (int u = 1; u <= 11; ++u) {
      const auto p = f->position(u, ball);
      std::printf("%2d %-14s %7.2f %7.2f\n", u, f->data().roles[static_cast<std::size_t>(u - 1)].name.c_str(), p.x(), p.y());
    }
    return 0;
  }
  std::cerr << "usage: " << argv[0] << " write DIR | check DIR | show FILE X Y\n";
  return 2;
}
