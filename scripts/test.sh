#!/usr/bin/env bash
# The whole test suite from a fresh Debian machine: installs what is missing, builds with warnings
# as errors, runs every test with ctest. Tests that need the recorded matches read ../shared/data
# (or $PARALLAX_SHARED_DATA) and skip, saying so, when it is absent.
# Then the same suite (less three long replays) again built with the address and
# undefined-behaviour sanitizers (-O1, -g1: line tables for the reports, less to compile), and
# a brief libFuzzer run of the message parser (scripts/fuzz.sh).
# PARALLAX_TEST_SANITIZE=0 skips the sanitizer stage, PARALLAX_TEST_FUZZ_SECONDS=0 the fuzz stage
# (defaults: on, 60 s); the CI runs all three.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
stage() { echo "== test.sh: $* ($(date +%T))"; }

stage "build and test"
build="${PARALLAX_TEST_BUILD_DIR:-$root/build-test}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPARALLAX_WERROR=ON
cmake --build "$build" -j"$(nproc)"
(cd "$build" && ctest --output-on-failure -j"$(nproc)" --timeout 600)

if [ "${PARALLAX_TEST_SANITIZE:-1}" != 0 ]; then
  stage "sanitizer build (address, undefined) and test"
  san="${PARALLAX_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
  cmake -S "$root" -B "$san" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DPARALLAX_SANITIZE=ON -DPARALLAX_BENCH=OFF
  cmake --build "$san" -j"$(nproc)" --target parallax_tests parallax_player parallax_coach
  # Any finding fails the test that met it (undefined behaviour too, not only memory errors).
  # The three long replays of whole recorded matches (about 440 s of sanitized test time, half
  # the stage) run only in the plain build above; the short replays (the bundled sample, the
  # gaussian switch) take the same code through the sanitizers.
  (cd "$san" && ASAN_OPTIONS=abort_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1 \
    UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --output-on-failure -j"$(nproc)" --timeout 900 \
      -E '^(DenoiseReplay\.Match01SubsetMargins|GaussianReplay\.Match01SubsetGaussianMargins|RecordedMessages\.EveryLineOfEveryOclFileParsesWithoutWarning)$')
fi

fuzz_seconds="${PARALLAX_TEST_FUZZ_SECONDS:-60}"
if [ "$fuzz_seconds" != 0 ]; then
  stage "fuzz the message parser for ${fuzz_seconds} s"
  PARALLAX_FUZZ_BUILD_DIR="${PARALLAX_FUZZ_BUILD_DIR:-$root/build-fuzz}" "$root/scripts/fuzz.sh" "$fuzz_seconds"
fi
stage "all passed"
