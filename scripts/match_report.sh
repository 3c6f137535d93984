#!/usr/bin/env bash
# What happened in matches, from the server's game logs: possession, territory, passes, dribbles,
# shots, goals and the touches before each, tackles, set plays, faults, per player; each figure
# per match and its mean with a 95 % interval; pictures with --plots. See docs/match_report.md.
# Usage: scripts/match_report.sh MATCH.rcg[.gz] ... [--team NAME] [--json OUT] [--plots DIR]
# A bad or truncated log is refused, naming the file and the line (exit status 1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
args=() team="" json="" plots=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --team) team="$2"; args+=(--team "$2"); shift ;;
    --json) json="$2"; shift ;;
    --plots) plots="$2"; shift ;;
    -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) args+=("$1") ;;
  esac
  shift
done
[[ ${#args[@]} -gt 0 ]] || { echo "usage: $0 MATCH.rcg[.gz] ... [--team NAME] [--json OUT] [--plots DIR]" >&2; exit 2; }
tool="$("$root/scripts/build_tool.sh" parallax_match_report)"
tmp=""
if [[ -n "$plots" && -z "$json" ]]; then
  tmp="$(mktemp "${TMPDIR:-/tmp}/match_report.XXXXXX.json")"
  json="$tmp"
fi
status=0
"$tool" "${args[@]}" ${json:+--json "$json"} || status=$?
if [[ -n "$plots" && -s "$json" ]]; then
  # Debian's matplotlib (python3-matplotlib, installed by install_deps.sh) lives in the system
  # python, which may not be the first python3 on PATH.
  py=/usr/bin/python3
  [[ -x "$py" ]] || py=python3
  "$py" -c 'import matplotlib' 2>/dev/null || "$root/scripts/install_deps.sh" >&2
  "$py" "$root/scripts/match_plots.py" "$json" "$plots" ${team:+--team "$team"} || status=1
fi
[[ -z "$tmp" ]] || rm -f "$tmp"
exit "$status"
