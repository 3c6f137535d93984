#!/usr/bin/env bash
# Checks the physics model against one recorded match: scripts/physics_check.sh MATCH_DIR
# (a folder holding match.rcg.gz and match.rcl.gz, like ../shared/data/match-01). Installs what
# the build needs and builds the tool when missing (scripts/build_tool.sh). Exits non-zero when
# any step falls outside the server's noise bounds.
set -euo pipefail

if [[ $# -lt 1 ]]; then
  echo "usage: $0 MATCH_DIR [--verbose]" >&2
  exit 2
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tool="$("$root/scripts/build_tool.sh" parallax_physics_check)"
exec "$tool" "$@"
