#!/usr/bin/env bash
# Starts the Parallax team: the goalie first, then the field players, then the online coach.
# Helios-compatible options (see --help), plus the tournament form: start.sh HOST TEAMDIR NUM
# (NUM 1 = goalie, 2-11 = a field player, 12 = the coach; that one process runs in the foreground).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

usage() {
  cat <<'USAGE'
Usage: start.sh [options]
       start.sh HOST TEAMDIR NUM        (tournament form: NUM 1 goalie, 2-11 player, 12 coach)
Options:
      --help                 print this help
  -h, --host HOST            server host (default: localhost)
  -p, --port PORT            server port for players (default: 6000)
  -P, --coach-port PORT      server port for the online coach (default: PORT + 2)
  -t, --teamname NAME        team name (default: Parallax)
  -n, --number N             start N players, the goalie first (default: 11)
  -u, --unum N               start only player N (1 = goalie); numbers are handed out by the
                             server in connection order
  -C, --without-coach        do not start the online coach
  -f, --formation DIR        formation directory, one file per situation (default: formations)
      --record DIR           record every received message to DIR/TEAM-N.ocl
      --log-dir DIR          where each process's output goes (default: /tmp/parallax-PORT)
      --version V            protocol version, 18 or 19 (default: 18)
      --estimator E          world-model estimator, denoiser or baseline (default: denoiser)
      --wait                 stay in the foreground until every started process has exited
Every option of the processes can also be set in conf/player.conf and conf/coach.conf; the command
line wins. kill.sh -p PORT stops exactly what this script started for PORT.
USAGE
}

find_bin() {  # prints the directory holding parallax_player, building it if needed
  local d
  for d in "${PARALLAX_BIN_DIR:-}" "$here/bin" "$here/build"; do
    if [ -n "$d" ] && [ -x "$d/parallax_player" ] && [ -x "$d/parallax_coach" ]; then
      echo "$d"; return 0
    fi
  done
  if [ -f "$here/CMakeLists.txt" ]; then
    echo "start.sh: building Parallax into $here/build" >&2
    cmake -S "$here" -B "$here/build" -DCMAKE_BUILD_TYPE=Release >&2
    cmake --build "$here/build" -j"$(nproc)" --target parallax_player parallax_coach >&2
    echo "$here/build"; return 0
  fi
  echo "start.sh: no parallax_player binary found (set PARALLAX_BIN_DIR)" >&2
  return 1
}

host=localhost port=6000 coach_port="" team=Parallax number=11 unum=0 with_coach=true
formation_dir="$here/formations" record="" log_dir="" version=18 estimator=denoiser wait=false

# Tournament form: three positional arguments, the last a number from 1 to 12.
if [ $# -eq 3 ] && [[ "$3" =~ ^([1-9]|1[0-2])$ ]] && [[ "$1" != -* ]]; then
  host="$1"; teamdir="$2"; num="$3"
  cd "$teamdir"
  here="$(pwd)"
  bin="$(find_bin)"
  if [ "$num" -eq 12 ]; then
    exec "$bin/parallax_coach" --config "$here/conf/coach.conf" --host "$host" --port 6002 \
      --formation "$here/formations"
  fi
  goalie=()
  [ "$num" -eq 1 ] && goalie=(--goalie)
  exec "$bin/parallax_player" --config "$here/conf/player.conf" --host "$host" --port 6000 \
    --formation "$here/formations" "${goalie[@]}"
fi

need() { if [ $# -lt 2 ]; then usage >&2; exit 1; fi; }
while [ $# -gt 0 ]; do
  case "$1" in
    --help) usage; exit 0 ;;
    -h|--host) need "$@"; host="$2"; shift ;;
    -p|--port) need "$@"; port="$2"; shift ;;
    -P|--coach-port) need "$@"; coach_port="$2"; shift ;;
    -t|--teamname) need "$@"; team="$2"; shift ;;
    -n|--number) need "$@"; number="$2"; shift ;;
    -u|--unum) need "$@"; unum="$2"; shift ;;
    -C|--without-coach) with_coach=false ;;
    -f|--formation) need "$@"; formation_dir="$2"; shift ;;
    --record) need "$@"; record="$2"; shift ;;
    --log-dir) need "$@"; log_dir="$2"; shift ;;
    --version) need "$@"; version="$2"; shift ;;
    --estimator) need "$@"; estimator="$2"; shift ;;
    --wait) wait=true ;;
    *) echo "start.sh: unknown option '$1'" >&2; usage >&2; exit 1 ;;
  esac
  shift
done

is_int() { [[ "$1" =~ ^[0-9]+$ ]]; }
for v in "$port" "$number" "$unum"; do
  is_int "$v" || { echo "start.sh: '$v' is not a number" >&2; exit 1; }
done
[ -n "$coach_port" ] || coach_port=$((port + 2))
is_int "$coach_port" || { echo "start.sh: '$coach_port' is not a number" >&2; exit 1; }
[ "$number" -ge 0 ] && [ "$number" -le 11 ] || { echo "start.sh: --number must be 0..11" >&2; exit 1; }
[ "$unum" -le 11 ] || { echo "start.sh: --unum must be 1..11" >&2; exit 1; }
formation="$formation_dir"
[ -f "$formation/normal.conf" ] || { echo "start.sh: no formation files in $formation" >&2; exit 1; }

if [ "${PARALLAX_DRY_RUN:-}" = 1 ]; then  # for tests: print what would start
  echo "host=$host port=$port coach_port=$coach_port team=$team number=$number unum=$unum" \
       "coach=$with_coach formation=$formation record=$record version=$version estimator=$estimator"
  exit 0
fi

bin="$(find_bin)"
[ -n "$log_dir" ] || log_dir="${TMPDIR:-/tmp}/parallax-$port"
mkdir -p "$log_dir"
run_dir="${PARALLAX_RUN_DIR:-${TMPDIR:-/tmp}/parallax-run}"
mkdir -p "$run_dir"
pid_file="$run_dir/port-$port.pids"

common=(--host "$host" --team "$team" --version "$version")
[ -n "$record" ] && common+=(--record "$record")
pids=()
launch() {  # name, command...
  local name="$1"; shift
  "$@" >"$log_dir/$team-$name.log" 2>&1 &
  pids+=("$!")
  echo "$!" >>"$pid_file"
}
player() {  # n
  local extra=()
  [ "$1" -eq 1 ] && extra=(--goalie)
  launch "$1" "$bin/parallax_player" --config "$here/conf/player.conf" "${common[@]}" \
    --port "$port" --formation "$formation" --estimator "$estimator" "${extra[@]}"
}

if [ "$unum" -gt 0 ]; then
  player "$unum"
else
  for ((n = 1; n <= number; n++)); do
    player "$n"
    # Numbers follow connection order: let each init reach the server before the next.
    if [ "$n" -eq 1 ]; then sleep 0.3; else sleep 0.05; fi
  done
fi
if $with_coach && [ "$unum" -eq 0 ]; then
  sleep 0.2
  launch coach "$bin/parallax_coach" --config "$here/conf/coach.conf" "${common[@]}" --port "$coach_port" \
    --formation "$formation"
fi
echo "start.sh: started ${#pids[@]} processes for $team on $host:$port (logs in $log_dir)"
if $wait; then wait; fi
