#!/usr/bin/env bash
# The whole test suite from a fresh Debian machine: installs what is missing, builds with warnings
# as errors, runs every test with ctest. Tests that need the recorded matches read ../shared/data
# (or $PARALLAX_SHARED_DATA) and skip, saying so, when it is absent.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
build="${PARALLAX_TEST_BUILD_DIR:-$root/build-test}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPARALLAX_WERROR=ON
cmake --build "$build" -j"$(nproc)"
cd "$build"
ctest --output-on-failure -j"$(nproc)" --timeout 600
