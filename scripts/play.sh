#!/usr/bin/env bash
# The main job: builds Parallax if needed and starts the whole team (11 players and the coach)
# against rcssserver on localhost:6000, staying in the foreground until the match ends. With no
# server listening there, it replays the bundled recorded sample through the world model instead
# and prints how accurate the estimates were. Extra arguments go to start.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
build="$root/build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target parallax_player parallax_coach parallax_denoise_report >/dev/null

udp_port_open() {  # is a UDP socket bound to this port on this machine?
  local hex
  hex=$(printf '%04X' "$1")
  grep -qi ":$hex " /proc/net/udp /proc/net/udp6 2>/dev/null
}

if udp_port_open 6000; then
  echo "play: rcssserver found on port 6000; starting Parallax"
  PARALLAX_BIN_DIR="$build" exec "$root/start.sh" --wait "$@"
fi
echo "play: no rcssserver on localhost:6000; replaying the bundled sample (data/sample) instead"
exec "$build/parallax_denoise_report" "$root/data/sample"
