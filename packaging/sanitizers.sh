#!/usr/bin/env bash
# The sanitizer stage of `quickstart.sh test`: builds the preset "fuzz" (clang 14, AddressSanitizer
# and UndefinedBehaviorSanitizer, libFuzzer targets) and runs the core and daemon tests under it,
# then every fuzz target for a fixed number of mutated inputs (tests/fuzz/README.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc 2>/dev/null || echo 2)"
build="$root/build/fuzz"

cmake -S "$root" --preset fuzz -B "$build" >/dev/null
# Only what the sanitized tests run: core, its tests, waymark-cli, waymarkd and the fuzz targets.
cmake --build "$build" -j "$jobs"

export QT_QPA_PLATFORM=offscreen
# A sanitizer report fails the test at once; leaks are reported too.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build" --output-on-failure -j "$jobs" -L 'unit|daemon|fuzz'
