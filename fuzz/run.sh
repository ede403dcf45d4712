#!/usr/bin/env bash
# Builds (if needed) and runs the libFuzzer targets (README "Fuzzing and sanitizers"):
#   bash fuzz/run.sh TARGET|all SECONDS [--keep-going]
# TARGET is one of the names below (full_deck, …; "all": each in turn, SECONDS each).
# First replays fuzz/regressions/TARGET/* (the crashes found so far: each must now pass),
# then fuzzes from the seed corpus (fuzz/make_corpus.py) plus the corpus kept from earlier
# runs in BUILD/fuzz/work/TARGET, with ASan + UBSan, -rss_limit_mb=2048 (and the same
# malloc limit) and -timeout=10 s per input. New crashing inputs go to
# BUILD/fuzz/artifacts/TARGET/. --keep-going: fork mode, carries on after a crash, OOM or
# timeout (for long runs that should collect several defects).
# Prints executions, exec/s and crashes per target; exits 1 if any target crashed.
# Environment: FUZZ_BUILD_DIR (default build-asan, preset asan), FUZZ_NICE (default 10),
# FUZZ_SEED (libFuzzer's -seed: the same mutations in every run), FUZZ_RUNS (-runs: at most
# this many inputs), FUZZ_NO_BUILD=1 (run the targets as built: while another build uses the
# binary dir). The CI smoke sets FUZZ_SEED=1 FUZZ_RUNS=8000: a prefix of the mutations
# a 20 s run with the same seed was seen to pass (README "Fuzzing and sanitizers").
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
targets_all=(full_deck flex_deck lateral_deck half_deck vehicle_deck fixed_format profile
             delta_r track_spectrum cli_values)
if [ $# -lt 2 ]; then
  echo "usage: fuzz/run.sh TARGET|all SECONDS [--keep-going]" >&2
  echo "targets: ${targets_all[*]}" >&2
  exit 2
fi
what="$1"; seconds="$2"; keep_going="${3:-}"
build="${FUZZ_BUILD_DIR:-$root/build-asan}"
nice_n="${FUZZ_NICE:-10}"
if [ "$what" = all ]; then targets=("${targets_all[@]}"); else targets=("$what"); fi
for t in "${targets[@]}"; do
  [[ " ${targets_all[*]} " == *" $t "* ]] || { echo "fuzz/run.sh: unknown target '$t'" >&2; exit 2; }
done

cd "$root"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake --preset asan ${FUZZ_BUILD_DIR:+-B "$build"} >/dev/null || exit 2
fi
build_targets=()
for t in "${targets[@]}"; do build_targets+=(--target "${t}_fuzzer"); done
if [ -z "${FUZZ_NO_BUILD:-}" ]; then
  nice -n "$nice_n" cmake --build "$build" -j2 "${build_targets[@]}" >"$build/fuzz-build.log" 2>&1 ||
    { tail -30 "$build/fuzz-build.log"; echo "fuzz/run.sh: build failed" >&2; exit 2; }
fi
python3 "$root/fuzz/make_corpus.py" "$build/fuzz" >/dev/null || exit 2

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
summary=()
for t in "${targets[@]}"; do
  bin="$build/fuzz/${t}_fuzzer"
  work="$build/fuzz/work/$t"; art="$build/fuzz/artifacts/$t"; log="$build/fuzz/logs/$t.log"
  mkdir -p "$work" "$art" "$(dirname "$log")"
  # 1. The regression inputs found so far.
  reg_total=0; reg_failed=0
  if [ -d "$root/fuzz/regressions/$t" ]; then
    for f in "$root/fuzz/regressions/$t"/*; do
      [ -f "$f" ] || continue
      case "$f" in *.md|*.txt) continue ;; esac
      reg_total=$((reg_total + 1))
      if ! nice -n "$nice_n" timeout 60 "$bin" -rss_limit_mb=2048 -timeout=10 "$f" \
           >"$log.regression" 2>&1; then
        reg_failed=$((reg_failed + 1))
        echo "fuzz/run.sh: $t: regression input fails: $f" >&2
        grep -m3 -E "ERROR|runtime error|terminate|what\(\)|out-of-memory|timeout" \
          "$log.regression" >&2
      fi
    done
  fi
  # 2. Fuzzing.
  before=$(find "$art" -type f | wc -l)
  touch "$log.start"
  opts=(-max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
        -dict="$build/fuzz/dict/$t.dict" -artifact_prefix="$art/" -max_len=65536)
  if [ -n "${FUZZ_SEED:-}" ]; then opts+=(-seed="$FUZZ_SEED"); fi   # CI: a repeatable smoke
  if [ -n "${FUZZ_RUNS:-}" ]; then opts+=(-runs="$FUZZ_RUNS"); fi   # at most this many inputs
  if [ "$keep_going" = --keep-going ]; then
    opts+=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1)
  fi
  nice -n "$nice_n" "$bin" "${opts[@]}" "$work" "$build/fuzz/corpus/$t" >"$log" 2>&1
  rc=$?
  execs=$(grep -oE "stat::number_of_executed_units: [0-9]+" "$log" | tail -1 | grep -oE "[0-9]+$")
  if [ -z "$execs" ]; then   # fork mode: the last status line
    execs=$(grep -oE "^#[0-9]+" "$log" | tail -1 | tr -d '#')
  fi
  rate=$(grep -oE "stat::average_exec_per_sec: [0-9]+" "$log" | tail -1 | grep -oE "[0-9]+$")
  [ -n "$rate" ] || rate=$(( ${execs:-0} / (seconds > 0 ? seconds : 1) ))
  crashes=$(( $(find "$art" -type f | wc -l) - before ))
  if [ $rc -ne 0 ] && [ $crashes -eq 0 ]; then crashes=1; fi
  line=$(printf "%-15s executions %10s  exec/s %7s  crashes %3d  regressions %d/%d failed" \
         "$t" "${execs:-0}" "${rate:-0}" "$crashes" "$reg_failed" "$reg_total")
  summary+=("$line")
  echo "$line"
  if [ $crashes -gt 0 ] && [ "$keep_going" != --keep-going ]; then
    grep -m1 -E "ERROR: (AddressSanitizer|UndefinedBehaviorSanitizer|libFuzzer)|runtime error|terminate called|what\(\)" \
      "$log" | sed "s/^/  $t: /"
    find "$art" -type f -newer "$log.start" | head -5 | sed "s/^/  input: /"
  fi
  if [ $crashes -gt 0 ] || [ $reg_failed -gt 0 ]; then status=1; fi
done
echo "--- fuzz summary (${seconds} s per target; logs in $build/fuzz/logs)"
printf "%s\n" "${summary[@]}"
exit $status
