#!/usr/bin/env bash
# Replays a recorded match (MATCH_DIR laid out like ../shared/data/match-01) through the world
# model with both estimators and reports their accuracy against the .rcg truth.
# Usage: scripts/denoise_report.sh MATCH_DIR [JSON_OUT]   (env DUMP=FILE: every estimate as CSV;
# HEAR=1: teammates' says are applied as a Parallax player applies them, for Parallax's own
# recordings, e.g. a batch played with scripts/batch.sh --record; ESTIMATOR=denoiser: one only)
# Installs what the build needs and builds the tool when missing (scripts/build_tool.sh).
set -euo pipefail
if [[ $# -lt 1 ]]; then
  echo "usage: $0 MATCH_DIR [JSON_OUT]" >&2
  exit 2
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tool="$("$root/scripts/build_tool.sh" parallax_denoise_report)"
exec "$tool" "$@"
