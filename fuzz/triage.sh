#!/usr/bin/env bash
# Groups the crashing inputs of fuzz/run.sh by their cause: replays each file of
# BUILD/fuzz/artifacts/TARGET/ (at most 200) and prints, per distinct signature (the
# sanitizer/exception line, numbers and addresses removed, and the first frame in src/),
# the count, one input and its first stack lines.
#   bash fuzz/triage.sh TARGET|all
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FUZZ_BUILD_DIR:-$root/build-asan}"
if [ "${1:-all}" = all ]; then
  targets=$(ls "$build/fuzz/artifacts" 2>/dev/null)
else
  targets="$1"
fi
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
for t in $targets; do
  dir="$build/fuzz/artifacts/$t"
  [ -d "$dir" ] || continue
  declare -A count=() example=() detail=()
  for f in $(ls -t "$dir" | head -200); do
    out=$(timeout 60 "$build/fuzz/${t}_fuzzer" -rss_limit_mb=2048 -timeout=10 "$dir/$f" 2>&1)
    [ $? -eq 0 ] && continue
    what=$(printf "%s\n" "$out" | grep -av "Running" | grep -a -m1 -E "ERROR: |runtime error|what\(\)|_fuzzer: " |
           sed -E 's/0x[0-9a-f]+//g; s/[0-9]+//g; s#/tmp/railfreq-fuzz-[A-Za-z0-9]*/.*#TMP/...#g' | cut -c1-160)
    frame=$(printf "%s\n" "$out" | grep -a -m1 -E "#[0-9]+ .* (/[^ ]*)?/src/" |
            sed -E 's/.* in //; s/ \(.*//' | cut -c1-160)
    key="$what | $frame"
    count[$key]=$(( ${count[$key]:-0} + 1 ))
    if [ -z "${example[$key]:-}" ]; then
      example[$key]="$dir/$f"
      detail[$key]=$(printf "%s\n" "$out" | grep -av "Running" | grep -a -E "ERROR: |runtime error|what\(\)|_fuzzer: |#[0-9]+ .*/src/" |
                     head -6)
    fi
  done
  echo "=== $t: ${#count[@]} distinct"
  for key in "${!count[@]}"; do
    echo "--- ${count[$key]}x  ${example[$key]}"
    printf "%s\n" "${detail[$key]}" | sed 's/^/    /'
  done
  unset count example detail
done
