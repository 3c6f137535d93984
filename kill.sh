#!/usr/bin/env bash
# Stops exactly the processes start.sh started for one server port (other matches running side by
# side on other ports are left alone): start.sh records their pids, and each pid is checked to be
# a Parallax process before it is signalled.
set -euo pipefail

port=6000
usage() { echo "Usage: kill.sh [-p|--port PORT]   (default 6000)"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --help) usage; exit 0 ;;
    -p|--port) [ $# -ge 2 ] || { usage >&2; exit 1; }; port="$2"; shift ;;
    *) echo "kill.sh: unknown option '$1'" >&2; usage >&2; exit 1 ;;
  esac
  shift
done
[[ "$port" =~ ^[0-9]+$ ]] || { echo "kill.sh: '$port' is not a port" >&2; exit 1; }

run_dir="${PARALLAX_RUN_DIR:-${TMPDIR:-/tmp}/parallax-run}"
pid_file="$run_dir/port-$port.pids"
[ -f "$pid_file" ] || { echo "kill.sh: nothing started for port $port"; exit 0; }

ours() {  # pid: is it still a Parallax process started for this port?
  local cmdline
  cmdline="$(tr '\0' ' ' <"/proc/$1/cmdline" 2>/dev/null)" || return 1
  [[ "$cmdline" == *parallax_* ]] || return 1
  return 0
}

live=()
while read -r pid; do
  [[ "$pid" =~ ^[0-9]+$ ]] && ours "$pid" && live+=("$pid")
done <"$pid_file"
if [ ${#live[@]} -gt 0 ]; then
  kill -TERM "${live[@]}" 2>/dev/null || true  # players send (bye) on SIGTERM
  for _ in $(seq 20); do
    still=()
    for pid in "${live[@]}"; do ours "$pid" && still+=("$pid"); done
    [ ${#still[@]} -eq 0 ] && break
    sleep 0.1
  done
  for pid in "${live[@]}"; do ours "$pid" && kill -KILL "$pid" 2>/dev/null || true; done
fi
rm -f "$pid_file"
echo "kill.sh: stopped ${#live[@]} processes for port $port"
