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

# Paths relative to the checkout, so that a fresh clone elsewhere hits the compiler cache.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1

build="$root/build/quickstart"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"

if [ "$mode" = test ]; then
  export QT_QPA_PLATFORM=offscreen
  ctest --test-dir "$build" --output-on-failure -j "$jobs"
  # The core and daemon tests again under ASan and UBSan, and the fuzz targets.
  "$root/packaging/sanitizers.sh"
elif [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  # The studio starts a simulated robot (waymarkd --sim) and drives its learning tour.
  exec "$build/app/studio/waymark" --demo
else
  echo "quickstart: no display (DISPLAY/WAYLAND_DISPLAY unset): running the demo scenario headless." >&2
  echo "quickstart: on a desktop this command opens the studio: $build/app/studio/waymark --demo" >&2
  out="${TMPDIR:-/tmp}/waymark-demo"
  mkdir -p "$out"
  "$build/app/cli/waymark-cli" scenario run "$root/resources/scenarios/tsukuba.scenario.json" \
    --report "$out/report.json" --out "$out"
  echo "demo: report and maps written to $out"
fi
