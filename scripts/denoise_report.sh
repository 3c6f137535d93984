#!/usr/bin/env bash
# Replays a recorded match (MATCH_DIR laid out like ../shared/data/match-01) through the world
# model with both estimators and reports their accuracy against the .rcg truth.
# Usage: scripts/denoise_report.sh MATCH_DIR [JSON_OUT]   (env DUMP=FILE: every estimate as CSV)
set -euo pipefail
if [[ $# -lt 1 ]]; then
  echo "usage: $0 MATCH_DIR [JSON_OUT]" >&2
  exit 2
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PARALLAX_BUILD_DIR:-$root/build-report}"
if [[ ! -x "$build/parallax_denoise_report" ]] || [[ -n "$(find "$root/src" -newer "$build/parallax_denoise_report" -name '*.[ch]*' -print -quit)" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPARALLAX_TESTS=OFF -DPARALLAX_BENCH=OFF >/dev/null
  make -C "$build" -j"$(nproc)" parallax_denoise_report >/dev/null
fi
exec "$build/parallax_denoise_report" "$@"
