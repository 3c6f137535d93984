// parallax_coach: the Parallax online coach process.
#include <iostream>

#include "agent/cli_options.h"

int main(int argc, char** argv) {
  const auto parsed = parallax::agent::parse_coach_options({argv + 1, argv + argc});
  if (!parsed.help.empty()) {
    std::cout << parsed.help;
    return 0;
  }
  if (!parsed.error.empty()) {
    std::cerr << "parallax_coach: " << parsed.error << "\n";
    return 2;
  }
  return parallax::agent::run_coach(*parsed.coach);
}
