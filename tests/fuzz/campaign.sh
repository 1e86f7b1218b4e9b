#!/usr/bin/env bash
# A long fuzz campaign: every target (or those named) for N executions each, one after another,
# on the preset "fuzz-campaign" (clang, -O2, UBSan; no ASan, which costs 2-3x the speed: a
# finding is then reproduced under the preset "fuzz"). Prints one line per target with its
# executions, time and result, and keeps libFuzzer's log in build/fuzz-campaign/logs/.
#   tests/fuzz/campaign.sh [-n 10000000] [-s SEED] [TARGET...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
runs=10000000
seed=1
while getopts "n:s:" o; do
  case "$o" in
    n) runs="$OPTARG" ;;
    s) seed="$OPTARG" ;;
    *) echo "usage: $0 [-n RUNS] [-s SEED] [TARGET...]" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
build="$root/build/fuzz-campaign"
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  mapfile -t targets < <(sed -n '/^set(WAYMARK_FUZZ_TARGETS/,/)/p' "$root/tests/fuzz/CMakeLists.txt" |
    sed 's/set(WAYMARK_FUZZ_TARGETS//; s/)//' | tr ' ' '\n' | grep -v '^$')
fi
cmake -S "$root" --preset fuzz-campaign -B "$build" >/dev/null
cmake --build "$build" --target "${targets[@]/%/_fuzz}" >/dev/null
mkdir -p "$build/logs"
status=0
for t in "${targets[@]}"; do
  found="$build/found/$t"
  mkdir -p "$found"
  regressions=()
  [ -d "$root/tests/fuzz/regressions/$t" ] && regressions=("$root/tests/fuzz/regressions/$t")
  log="$build/logs/$t-seed$seed.log"
  start=$(date +%s)
  rc=0
  "$build/tests/fuzz/${t}_fuzz" -runs="$runs" -seed="$seed" -max_len=65536 -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/logs/$t-" \
    "$found" "$root/tests/fuzz/corpus/$t" "${regressions[@]}" >"$log" 2>&1 || rc=$?
  secs=$(( $(date +%s) - start ))
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -1)
  result=$([ $rc -eq 0 ] && echo "0 crashes" || echo "FINDING (exit $rc), see $log")
  [ $rc -eq 0 ] || status=1
  printf '%-16s %12s executions %6d s  %s\n' "$t" "${execs:-?}" "$secs" "$result"
done
exit $status
