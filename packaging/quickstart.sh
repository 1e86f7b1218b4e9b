#!/usr/bin/env bash
# The README's two quick-start commands:
#   packaging/quickstart.sh demo   install what is missing, build, run the demo
#   packaging/quickstart.sh test   install what is missing, build, run every test
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-}"
case "$mode" in
  demo|test) ;;
  *) echo "usage: $0 demo|test" >&2; exit 2 ;;
esac

"$root/packaging/install-deps.sh"

build="$root/build/quickstart"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"

if [ "$mode" = test ]; then
  export QT_QPA_PLATFORM=offscreen
  ctest --test-dir "$build" --output-on-failure -j "$jobs"
else
  out="${TMPDIR:-/tmp}/waymark-demo"
  mkdir -p "$out"
  "$build/app/cli/waymark-cli" scenario run "$root/resources/scenarios/tsukuba.scenario.json" \
    --report "$out/report.json" --out "$out"
  echo "demo: report and robot map written to $out"
fi
