#!/usr/bin/env bash
# Checks the physics model against one recorded match: scripts/physics_check.sh MATCH_DIR
# (a folder holding match.rcg.gz and match.rcl.gz, like ../shared/data/match-01). Builds the tool
# in $PARALLAX_BUILD_DIR (default build-physics) if missing. Exits non-zero when any step falls
# outside the server's noise bounds.
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: $0 MATCH_DIR [--verbose]" >&2
  exit 2
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PARALLAX_BUILD_DIR:-$root/build-physics}"
tool="$build/parallax_physics_check"
if [[ ! -x "$tool" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" --target parallax_physics_check -j "$(nproc)" >/dev/null
fi
exec "$tool" "$@"
