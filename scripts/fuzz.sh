#!/usr/bin/env bash
# Fuzzes the message parser with libFuzzer (clang, address + undefined-behaviour sanitizers) for a
# bounded time, seeded from the recorded matches in ../shared/data (or $PARALLAX_SHARED_DATA).
# Usage: scripts/fuzz.sh [SECONDS]   (default 60; the CI runs it briefly, see scripts/test.sh)
# Environment: PARALLAX_FUZZ_BUILD_DIR (default build-fuzz), PARALLAX_FUZZ_JOBS (parallel fuzzing
# processes, default 1). A crash leaves its input in the build directory (crash-*) and fails.
# fuzz/regressions/ holds inputs that once failed; they are run first, every time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "usage: scripts/fuzz.sh [SECONDS]" >&2; exit 2; }
build="${PARALLAX_FUZZ_BUILD_DIR:-$root/build-fuzz}"
data="${PARALLAX_SHARED_DATA:-$root/../shared/data}"
jobs="${PARALLAX_FUZZ_JOBS:-1}"

"$root/scripts/install_deps.sh"  # quick when everything is there
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPARALLAX_FUZZ=ON -DPARALLAX_TESTS=OFF -DPARALLAX_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target parallax_parser_fuzz

seed="$build/corpus-seed"
corpus="$build/corpus"
rm -rf "$seed"
mkdir -p "$corpus"
python3 "$root/fuzz/build_corpus.py" "$data" "$seed"

cd "$build"
log="$build/fuzz.log"
echo "fuzz: parser for ${seconds} s (log: $log)"
set +e
extra=()
[ "$jobs" -gt 1 ] && extra=(-jobs="$jobs" -workers="$jobs")
./parallax_parser_fuzz -max_total_time="$seconds" -max_len=16384 -timeout=5 -rss_limit_mb=2048 \
  -print_final_stats=1 "${extra[@]}" "$corpus" "$seed" "$root/fuzz/regressions" >"$log" 2>&1
rc=$?
set -e
logs=("$log")
[ "$jobs" -gt 1 ] && logs+=(fuzz-*.log)
execs="$( (grep -h 'stat::number_of_executed_units' "${logs[@]}" 2>/dev/null || true) | awk '{s += $2} END {print s + 0}')"
echo "fuzz: exit $rc, $execs executions in ${seconds} s, corpus $(find "$corpus" -type f | wc -l) inputs"
if [ "$rc" -ne 0 ]; then
  tail -n 60 "$log" >&2
  echo "fuzz: FAILED (crash inputs: $(ls "$build"/crash-* "$build"/timeout-* "$build"/oom-* 2>/dev/null | tr '\n' ' '))" >&2
  exit 1
fi
