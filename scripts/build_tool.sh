#!/usr/bin/env bash
# Builds one of the project's tools when it is missing or older than the sources, after
# installing what the build needs (scripts/install_deps.sh), and prints the binary's path.
# Usage: scripts/build_tool.sh TARGET   (env PARALLAX_BUILD_DIR, default build-tools)
set -euo pipefail
[[ $# -eq 1 ]] || { echo "usage: $0 TARGET" >&2; exit 2; }
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PARALLAX_BUILD_DIR:-$root/build-tools}"
bin="$build/$1"
if [[ ! -x "$bin" ]] || [[ -n "$(find "$root/src" "$root/CMakeLists.txt" -newer "$bin" -name '*.[ch]*' -print -quit)" ]] ||
   [[ "$root/CMakeLists.txt" -nt "$bin" ]]; then
  "$root/scripts/install_deps.sh" >&2
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPARALLAX_TESTS=OFF -DPARALLAX_BENCH=OFF >/dev/null
  cmake --build "$build" -j"$(nproc)" --target "$1" >/dev/null
fi
echo "$bin"
