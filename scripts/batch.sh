#!/usr/bin/env bash
# Plays N matches of Parallax against another team (any team whose start.sh takes the helios-style
# options -h HOST -p PORT [-t NAME]) on an rcssserver binary you provide (the project never builds
# the server), several at once on separate ports, scheduled by GNU parallel: local slots by
# default, other machines through parallel's ssh login file. Keeps every match's logs, prints a
# results table (scores, W/D/L, goals, mean goal difference with a 95 % interval, body-command
# discipline, crashes, memory) and writes it as CSV. See docs/batch.md.
set -euo pipefail

self="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/$(basename "${BASH_SOURCE[0]}")"
root="$(cd "$(dirname "$self")/.." && pwd)"

usage() {
  cat <<'USAGE'
Usage: scripts/batch.sh -o TEAMDIR [options]
       scripts/batch.sh --summary RESULTS.csv       (print the table of a finished batch again)
       scripts/batch.sh --report OUT [TEAM]         (the match report of a finished batch again)
Options:
      --help                 print this help
  -o, --opponent DIR         the other team's directory; DIR/start.sh is started with
                             -h 127.0.0.1 -p PORT [-t NAME] (helios-style options)
      --opponent-name NAME   team name passed to the opponent with -t (default: its own default)
  -n, --matches N            number of matches (default: 10)
  -j, --jobs N               matches played at once on each host (default: 1)
  -m, --mode MODE            synch (server::synch_mode, as fast as the clients allow; default)
                             or real (real time, about 10 minutes per match)
  -p, --base-port PORT       first server port; job slot k uses PORT + 10*(k-1) and the two
                             ports above it (default: 20000)
  -d, --out DIR              where logs and results go (default: batch-out/YYYYmmdd-HHMMSS)
      --csv FILE             results CSV (default: OUT/results.csv)
      --server BIN           rcssserver binary (default: $RCSSSERVER, else rcssserver on PATH)
      --server-opts "OPTS"   extra server arguments, word-split (e.g. "server::half_time=100")
      --sides S              Parallax plays left, right or alternate (default: alternate, odd
                             matches left)
  -t, --teamname NAME        Parallax's team name (default: Parallax)
      --bin-dir DIR          Parallax binaries (default: $PARALLAX_BIN_DIR, else build/ of the
                             checkout, built there once if missing)
      --sshloginfile FILE    spread matches over hosts with GNU parallel's ssh login file (each
                             host needs the same paths for this checkout, the opponent and the
                             server; ':' in the file is this machine); logs are copied back
      --match-timeout S      wall-clock limit per match (default: 1200 synch, 1500 real)
      --min-share X          a Parallax player must send exactly one body command in at least
                             this share of play-on cycles, from the server's .rcl (default 0.99)
      --record               Parallax's processes record what they receive (start.sh --record)
                             into the match directory's left/ or right/, the layout that
                             scripts/denoise_report.sh MATCH_DIR reads
Exit status: 0 when every match completed with no crash, no stall and every player at or above
--min-share; 1 otherwise; 2 on a usage error.
USAGE
}

die_usage() { echo "batch.sh: $*" >&2; usage >&2; exit 2; }

# ---------------------------------------------------------------------------------------------
# Summary: the table, W/D/L, goals, mean goal difference with a 95 % Student-t interval.
summary() {  # csv file
  python3 - "$1" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
if not rows:
    print("batch: no matches in", sys.argv[1]); sys.exit(1)
T = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
     2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
     2.052, 2.048, 2.045, 2.042]
def t975(df):
    return T[df - 1] if df <= len(T) else 1.96 + 2.5 / df
def num(s, default=float("nan")):
    try: return float(s)
    except ValueError: return default
print(f"{'match':>5} {'side':>4} {'score':>7}  {'res':>3} {'complete':>8} {'players':>7} "
      f"{'body_min':>8} {'missed_max':>10} {'unparsed':>8} {'rss100_kB':>9} {'rssend_kB':>9} "
      f"{'wall_s':>6}  status")
for r in rows:
    print(f"{r['match']:>5} {r['parallax_side']:>4} {r['our_goals']:>3}-{r['their_goals']:<3}  "
          f"{r['result']:>3} {r['complete']:>8} {r['players_with_stats']:>7} "
          f"{r['body_share_min']:>8} {r['playon_missed_max']:>10} {r['unparsed']:>8} "
          f"{r['rss_cycle100_max_kb']:>9} {r['rss_exit_max_kb']:>9} {r['wall_s']:>6}  {r['status']}")
played = [r for r in rows if r["result"] in ("W", "D", "L") and r["complete"] == "yes"]
w = sum(r["result"] == "W" for r in played)
d = sum(r["result"] == "D" for r in played)
l = sum(r["result"] == "L" for r in played)
gf = sum(int(r["our_goals"]) for r in played)
ga = sum(int(r["their_goals"]) for r in played)
gd = [int(r["our_goals"]) - int(r["their_goals"]) for r in played]
n = len(gd)
opp = played[0]["opponent"] if played else "?"
print()
print(f"matches {len(rows)}, complete {n}: W {w}  D {d}  L {l}   goals {gf}:{ga} "
      f"against {opp}")
if n >= 2:
    mean = sum(gd) / n
    sd = math.sqrt(sum((x - mean) ** 2 for x in gd) / (n - 1))
    half = t975(n - 1) * sd / math.sqrt(n)
    print(f"mean goal difference {mean:+.2f} +- {half:.2f} (95 % interval "
          f"[{mean - half:+.2f}, {mean + half:+.2f}], n = {n})")
elif n == 1:
    print(f"mean goal difference {gd[0]:+.2f} (one match: no interval)")
shares = [num(r["body_share_min"]) for r in rows if r["body_share_min"] not in ("", "nan")]
missed = [num(r["playon_missed_max"]) for r in rows if r["playon_missed_max"] not in ("", "nan")]
crashed = sum(r["players_with_stats"] != "11" for r in rows)
stalled = sum(r["stall"] == "yes" for r in rows)
incomplete = sum(r["complete"] != "yes" for r in rows)
if shares:
    print(f"body command in exactly one of each play-on cycle (server .rcl), lowest player share: "
          f"{min(shares):.4f}")
if missed:
    print(f"play-on cycles without a body command (players' own count), worst player: "
          f"{max(missed) * 100:.2f} %")
growth = [num(r["rss_growth_max_kb"]) for r in rows if r["rss_growth_max_kb"] not in ("", "nan")]
if growth:
    print(f"resident memory per player: cycle 100 up to {max(num(r['rss_cycle100_max_kb']) for r in rows):.0f} kB, "
          f"exit up to {max(num(r['rss_exit_max_kb']) for r in rows):.0f} kB, largest growth "
          f"{max(growth):.0f} kB")
print(f"incomplete matches {incomplete}, matches with a missing player stats line (crash) "
      f"{crashed}, stalls {stalled}")
bad = sum(r["status"] != "ok" for r in rows)
print("all matches ok" if bad == 0 else f"{bad} match(es) not ok")
sys.exit(0 if bad == 0 else 1)
PY
}

# ---------------------------------------------------------------------------------------------
# One match (run by GNU parallel, possibly on another host). Prints one CSV row on stdout.
csv_header="match,host,port,mode,parallax_side,opponent,left,right,left_score,right_score,our_goals,their_goals,result,complete,end_cycle,stall,players_with_stats,body_share_min,playon_missed_max,unparsed,rss_cycle100_max_kb,rss_exit_max_kb,rss_growth_max_kb,wall_s,status,logdir"

udp_port_bound() {  # port: is some socket bound to this UDP port?
  local hex
  hex="$(printf '%04X' "$1")"
  grep -qi ":$hex " /proc/net/udp 2>/dev/null
}

run_match() {
  local id="" slot=1 base_port=20000 mode=synch out="" server="" server_opts="" sides=alternate
  local team=Parallax opponent="" opponent_name="" bin_dir="" timeout="" min_share=0.99 record=no
  while [ $# -gt 0 ]; do
    case "$1" in
      --id) id="$2"; shift ;;
      --slot) slot="$2"; shift ;;
      --base-port) base_port="$2"; shift ;;
      --mode) mode="$2"; shift ;;
      --out) out="$2"; shift ;;
      --server) server="$2"; shift ;;
      --server-opts) server_opts="$2"; shift ;;
      --sides) sides="$2"; shift ;;
      --teamname) team="$2"; shift ;;
      --opponent) opponent="$2"; shift ;;
      --opponent-name) opponent_name="$2"; shift ;;
      --bin-dir) bin_dir="$2"; shift ;;
      --match-timeout) timeout="$2"; shift ;;
      --min-share) min_share="$2"; shift ;;
      --record) record="$2"; shift ;;
      *) echo "batch.sh --run-match: unknown option $1" >&2; exit 2 ;;
    esac
    shift
  done
  local port=$((base_port + 10 * (slot - 1)))
  local mdir
  mdir="$out/match-$(printf '%03d' "$id")"
  rm -rf "$mdir"
  mkdir -p "$mdir"
  local synch=true
  [ "$mode" = real ] && synch=false
  [ -n "$timeout" ] || { if $synch; then timeout=1200; else timeout=1500; fi; }
  local ours_left=true
  case "$sides" in
    right) ours_left=false ;;
    alternate) [ $((id % 2)) -eq 1 ] || ours_left=false ;;
  esac

  local conf marker start_ts
  conf="$(mktemp -d "${TMPDIR:-/tmp}/parallax-batch-conf.XXXXXX")"
  marker="parallax_batch_$$_${id}_$(date +%s%N)"
  start_ts="$(date +%s)"
  for p in "$port" $((port + 1)) $((port + 2)); do
    if udp_port_bound "$p"; then
      echo "batch: match $id: UDP port $p is already in use; skipped" >&2
      rmdir "$conf"
      echo "$id,$(hostname),$port,$mode,,,,,,,,,,no,,,0,,,,,,,0,port_busy,$mdir"
      return 0
    fi
  done

  # shellcheck disable=SC2206
  local extra=( $server_opts )
  PARALLAX_BATCH_MATCH="$marker" RCSS_CONF_DIR="$conf" setsid "$server" \
    server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
    server::auto_mode=true server::synch_mode="$synch" server::connect_wait=300 \
    server::kick_off_wait=20 server::game_over_wait=10 server::nr_extra_halfs=0 \
    server::penalty_shoot_outs=false server::game_logging=true server::text_logging=true \
    server::game_log_dir="$mdir" server::text_log_dir="$mdir" server::game_log_compression=0 \
    server::text_log_compression=0 server::game_log_fixed=true server::text_log_fixed=true \
    server::game_log_fixed_name=match server::text_log_fixed_name=match \
    server::game_log_dated=false server::text_log_dated=false "${extra[@]}" \
    >"$mdir/server.log" 2>&1 </dev/null &
  local spid=$!
  for _ in $(seq 50); do udp_port_bound "$port" && break; sleep 0.1; done

  local rec=()
  if [ "$record" = yes ]; then
    if $ours_left; then rec=(--record "$mdir/left"); else rec=(--record "$mdir/right"); fi
  fi
  start_parallax() {
    PARALLAX_BATCH_MATCH="$marker" PARALLAX_BIN_DIR="$bin_dir" PARALLAX_RUN_DIR="$mdir/run" \
      "$root/start.sh" -h 127.0.0.1 -p "$port" -t "$team" --log-dir "$mdir/parallax" \
      "${rec[@]}" >"$mdir/parallax-start.log" 2>&1 </dev/null
  }
  start_opponent() {
    local name=()
    [ -n "$opponent_name" ] && name=(-t "$opponent_name")
    (cd "$opponent" && PARALLAX_BATCH_MATCH="$marker" setsid ./start.sh -h 127.0.0.1 -p "$port" \
      "${name[@]}" >"$mdir/opponent.log" 2>&1 </dev/null &)
  }
  # The first team to connect plays left; give its goalie and players time to get there.
  if $ours_left; then start_parallax; sleep 2; start_opponent; else start_opponent; sleep 3; start_parallax; fi

  local waited=0
  while kill -0 "$spid" 2>/dev/null && [ "$waited" -lt "$timeout" ]; do sleep 1; waited=$((waited + 1)); done
  local timed_out=no
  if kill -0 "$spid" 2>/dev/null; then
    timed_out=yes
    kill -TERM "$spid" 2>/dev/null || true
    sleep 3
    kill -KILL "$spid" 2>/dev/null || true
  fi
  wait "$spid" 2>/dev/null || true
  # Give our processes their own chance to notice (they must exit within 3 s), then end whatever
  # this match started and is still there (marked by PARALLAX_BATCH_MATCH in its environment).
  sleep 3
  local sig pid left_over=()
  for sig in TERM KILL; do
    left_over=()
    for pid in $(grep -lz "^PARALLAX_BATCH_MATCH=$marker\$" /proc/[0-9]*/environ 2>/dev/null | cut -d/ -f3); do
      [ "$pid" = "$$" ] || [ "$pid" = "$BASHPID" ] || left_over+=("$pid")
    done
    [ ${#left_over[@]} -gt 0 ] || break
    kill -s "$sig" "${left_over[@]}" 2>/dev/null || true
    sleep 1
  done
  rm -rf "$conf"
  local wall=$(( $(date +%s) - start_ts ))

  # Result from the game log: the last (team T L R SL SR) line and the last play mode.
  local lname="" rname="" lscore="" rscore="" end_cycle="" complete=no
  if [ -f "$mdir/match.rcg" ]; then
    read -r _ _ lname rname lscore rscore _ < <(grep '^(team ' "$mdir/match.rcg" | tail -n 1 | tr -d '()') || true
    end_cycle="$(grep '^(show ' "$mdir/match.rcg" | tail -n 1 | awk '{print $2}')" || true
    [ "$(grep '^(playmode ' "$mdir/match.rcg" | tail -n 1 | tr -d '()' | awk '{print $3}')" = time_over ] && complete=yes
  fi
  local stall=no
  grep -q "Waiting too long" "$mdir/server.log" 2>/dev/null && stall=yes
  [ "$timed_out" = yes ] && stall=yes
  local our="" their="" result="" side=l opp_name="$opponent_name"
  $ours_left || side=r
  if [ -n "$lscore" ]; then
    if $ours_left; then our=$lscore; their=$rscore; opp_name=$rname; else our=$rscore; their=$lscore; opp_name=$lname; fi
    if [ "$our" -gt "$their" ]; then result=W; elif [ "$our" -lt "$their" ]; then result=L; else result=D; fi
  fi
  # Command discipline from the server's text log.
  local share_min=""
  if [ -f "$mdir/match.rcl" ]; then
    python3 "$root/scripts/rcl_report.py" "$mdir/match.rcl" --team "$team" --min-share "$min_share" \
      >"$mdir/rcl_report.txt" 2>&1 || true
    share_min="$(awk 'NR > 1 && NF == 6 { if (m == "" || $6 < m) m = $6 } END { print m }' "$mdir/rcl_report.txt")"
  fi
  # Each player's own statistics line (printed at exit): a missing one means it crashed.
  local stats_lines players=0 missed_max="" unparsed="" rss100="" rssexit="" growth=""
  stats_lines="$(grep -h "^stats $team-[0-9]*:" "$mdir"/parallax/"$team"-[0-9]*.log 2>/dev/null || true)"
  if [ -n "$stats_lines" ]; then
    players="$(printf '%s\n' "$stats_lines" | wc -l)"
    read -r missed_max unparsed rss100 rssexit growth < <(printf '%s\n' "$stats_lines" | awk '
      { po = 0; miss = 0; unp = 0; r100 = 0; rexit = 0
        for (i = 1; i <= NF; i++) {
          if ($i == "play_on" && $(i+1) == "cycles" && $(i+2) ~ /^[0-9]+,$/) po = $(i+2) + 0
          if ($i == "without" && $(i+1) == "body" && $(i+2) == "command") miss = $(i+3) + 0
          if ($i == "unparsed" && $(i+1) == "messages") unp = $(i+2) + 0
          if ($i == "cycle" && $(i+1) == "100") r100 = $(i+2) + 0
          if ($i == "exit") rexit = $(i+1) + 0
        }
        share = po > 0 ? miss / po : 0
        if (share > mm) mm = share
        u += unp
        if (r100 > m100) m100 = r100
        if (rexit > mexit) mexit = rexit
        if (r100 > 0 && rexit - r100 > g) g = rexit - r100
      }
      END { printf "%.4f %d %d %d %d\n", mm, u, m100, mexit, g }')
  fi
  local status=ok
  [ "$complete" = yes ] || status=incomplete
  [ "$stall" = no ] || status=stall
  [ "$players" -eq 11 ] || status=crash
  if [ -n "$share_min" ] && awk -v s="$share_min" -v m="$min_share" 'BEGIN { exit !(s < m) }'; then
    [ "$status" = ok ] && status=body_share
  fi
  echo "$id,$(hostname),$port,$mode,$side,$opp_name,$lname,$rname,$lscore,$rscore,$our,$their,$result,$complete,$end_cycle,$stall,$players,$share_min,$missed_max,$unparsed,$rss100,$rssexit,$growth,$wall,$status,$mdir" |
    tee "$mdir/result.csv"
}

# ---------------------------------------------------------------------------------------------
# The match report of a batch's folder: OUT/report.txt, OUT/report.json and OUT/plots/.
report() {  # out team
  local rcgs=()
  mapfile -t rcgs < <(ls "$1"/match-*/match.rcg 2>/dev/null)
  [ ${#rcgs[@]} -gt 0 ] || { echo "batch: no game logs for the match report in $1" >&2; return 1; }
  echo
  echo "match report ($1/report.txt, report.json, plots/):"
  "$root/scripts/match_report.sh" "${rcgs[@]}" --team "$2" --json "$1/report.json" --plots "$1/plots" |
    tee "$1/report.txt"
  return "${PIPESTATUS[0]}"
}

case "${1:-}" in
  --run-match) shift; run_match "$@"; exit 0 ;;
  --summary) [ $# -eq 2 ] || die_usage "--summary takes one CSV file"; summary "$2"; exit $? ;;
  --report) [ $# -ge 2 ] || die_usage "--report takes a batch folder [team]"; report "$2" "${3:-Parallax}"; exit $? ;;
esac

opponent="" opponent_name="" matches=10 jobs=1 mode=synch base_port=20000 out="" csv=""
server="${RCSSSERVER:-}" server_opts="" sides=alternate team=Parallax bin_dir="${PARALLAX_BIN_DIR:-}"
sshloginfile="" timeout="" min_share=0.99 record=no
need() { [ $# -ge 2 ] || die_usage "$1 needs a value"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --help) usage; exit 0 ;;
    -o|--opponent) need "$@"; opponent="$2"; shift ;;
    --opponent-name) need "$@"; opponent_name="$2"; shift ;;
    -n|--matches) need "$@"; matches="$2"; shift ;;
    -j|--jobs) need "$@"; jobs="$2"; shift ;;
    -m|--mode) need "$@"; mode="$2"; shift ;;
    -p|--base-port) need "$@"; base_port="$2"; shift ;;
    -d|--out) need "$@"; out="$2"; shift ;;
    --csv) need "$@"; csv="$2"; shift ;;
    --server) need "$@"; server="$2"; shift ;;
    --server-opts) need "$@"; server_opts="$2"; shift ;;
    --sides) need "$@"; sides="$2"; shift ;;
    -t|--teamname) need "$@"; team="$2"; shift ;;
    --bin-dir) need "$@"; bin_dir="$2"; shift ;;
    --sshloginfile) need "$@"; sshloginfile="$2"; shift ;;
    --match-timeout) need "$@"; timeout="$2"; shift ;;
    --min-share) need "$@"; min_share="$2"; shift ;;
    --record) record=yes ;;
    *) die_usage "unknown option '$1'" ;;
  esac
  shift
done

[ -n "$opponent" ] || die_usage "--opponent TEAMDIR is required"
[ -x "$opponent/start.sh" ] || die_usage "no executable start.sh in '$opponent'"
opponent="$(cd "$opponent" && pwd)"
for v in "$matches" "$jobs" "$base_port"; do [[ "$v" =~ ^[0-9]+$ ]] || die_usage "'$v' is not a number"; done
[ "$matches" -ge 1 ] && [ "$jobs" -ge 1 ] || die_usage "--matches and --jobs must be at least 1"
[ "$base_port" -ge 1024 ] && [ "$base_port" -le 65000 ] || die_usage "--base-port must be 1024..65000"
case "$mode" in synch|real) ;; *) die_usage "--mode must be synch or real" ;; esac
case "$sides" in left|right|alternate) ;; *) die_usage "--sides must be left, right or alternate" ;; esac
[[ "$team" =~ ^[A-Za-z0-9_-]{1,15}$ ]] || die_usage "team name '$team' must be 1-15 of [A-Za-z0-9_-]"
if [ -z "$server" ]; then
  server="$(command -v rcssserver || true)"
  [ -n "$server" ] || { echo "batch.sh: no rcssserver: put it on PATH, set RCSSSERVER or pass --server (the project does not build it)" >&2; exit 2; }
fi
[ -x "$server" ] || { echo "batch.sh: '$server' is not executable" >&2; exit 2; }
server="$(cd "$(dirname "$server")" && pwd)/$(basename "$server")"
command -v parallel >/dev/null || "$root/scripts/install_deps.sh" >&2
[ -n "$out" ] || out="$root/batch-out/$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
[ -n "$csv" ] || csv="$out/results.csv"

if [ -z "$bin_dir" ]; then
  # The checkout's own build, brought up to date (an incremental build is quick when nothing
  # changed; stale binaries would measure old code).
  bin_dir="$root/build"
  "$root/scripts/install_deps.sh" >&2
  echo "batch.sh: building Parallax into $bin_dir" >&2
  cmake -S "$root" -B "$bin_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$bin_dir" -j"$(nproc)" --target parallax_player parallax_coach >/dev/null
fi
bin_dir="$(cd "$bin_dir" && pwd)"

remote=()
if [ -n "$sshloginfile" ]; then
  [ -f "$sshloginfile" ] || die_usage "no ssh login file '$sshloginfile'"
  remote=(--sshloginfile "$sshloginfile" --return "$out/match-{=\$_=sprintf('%03d',\$_)=}")
fi

echo "batch: $matches matches of $team against $opponent, $mode mode, $jobs at a time per host," \
  "ports from $base_port; logs in $out" >&2
echo "$csv_header" >"$csv"
# -q keeps every argument one word on the remote shell too; {%} is the job slot (1..jobs), which
# picks the ports, so two matches never share a port on one host.
parallel --will-cite -q -j "$jobs" --joblog "$out/joblog" "${remote[@]}" \
  "$self" --run-match --id {} --slot {%} --base-port "$base_port" --mode "$mode" --out "$out" \
  --server "$server" --server-opts "$server_opts" --sides "$sides" --teamname "$team" \
  --opponent "$opponent" --opponent-name "$opponent_name" --bin-dir "$bin_dir" \
  --match-timeout "${timeout:-}" --min-share "$min_share" --record "$record" ::: $(seq 1 "$matches") |
  sort -t, -k1,1n >>"$csv" || true
echo "batch: results in $csv" >&2
status=0
summary "$csv" || status=$?
# The match report over the batch's game logs: possession, passes, shots, goals against and how
# each goal came about, per match and with 95 % intervals, beside the W/D/L above.
report "$out" "$team" || status=1
exit "$status"
