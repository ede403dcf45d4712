#!/usr/bin/env bash
# Wall time of the Manchester track case 2 (inputs/timesim/manchester_track_case2.deck) with
# the nonlinear profile contact and with the quasi-linear contact, measured in the same run,
# best of N, with CVODE's step statistics; the ratio nonlinear/linear is the figure to track.
# Published figure for comparison: Universal Mechanism 0.90 s CPU for vehicle 1,
# track case 2, on a 2.4 GHz Pentium 4. A benchmark, not a test: no thresholds.
#   bench/timesim_track_case2.sh [RUNS] [railfreq-timesim options for both runs, e.g. --atol 1e-6]
# With BENCH_ACCURACY=1 it also integrates both contacts at rtol 1e-8, atol 1e-10 m and
# prints the largest deviation (mm) of every lateral.csv column of the timed runs from them
# (the references take no other options).
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
shift || true
extra=("$@")
cmake --build --preset release --target railfreq-timesim >/dev/null
deck=inputs/timesim/manchester_track_case2.deck
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
best() {  # best wall time (s) of $runs runs with options "$@"; keeps the last run in $out/$1
  local name=$1
  shift
  local b=1e9
  for _ in $(seq "$runs"); do
    ./build/bin/railfreq-timesim "$deck" --out "$out/$name" "$@" >"$out/log"
    local w
    w=$(python3 -c "import json;print(json.load(open('$out/$name/results.json'))['wall_time_s'])")
    b=$(python3 -c "print(min($b, $w))")
  done
  grep -E "^Integrator" "$out/log" | sed 's/^/  /' >&2
  echo "$b"
}
deviation() {  # largest |Δ| (mm) over the lateral.csv columns of run $1 against run $2
  python3 - "$out/$1/lateral.csv" "$out/$2/lateral.csv" <<'PY'
import csv, sys
a, b = ([[float(x) for x in r] for r in list(csv.reader(open(f)))[1:]] for f in sys.argv[1:])
print(f"{1e3 * max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra[1:], rb[1:])):.4f}")
PY
}
echo "track case 2, 4 s simulated, options: ${extra[*]:-(defaults: rtol 1e-6, atol 1e-7 m)}" \
     "(best of $runs; $(nproc) cores: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2))"
nl=$(best nonlinear "${extra[@]}")
lin=$(best linear --linear-contact "${extra[@]}")
python3 - "$nl" "$lin" <<'PY'
import sys
nl, lin = map(float, sys.argv[1:])
print(f"nonlinear profile contact : {nl:7.3f} s wall")
print(f"quasi-linear contact      : {lin:7.3f} s wall")
print(f"ratio nonlinear/linear    : {nl/lin:7.2f}")
print(f"vs Universal Mechanism 0.90 s CPU (Pentium 4): {nl/0.90:6.2f} x")
PY
if [[ "${BENCH_ACCURACY:-0}" == 1 ]]; then
  tight=(--tolerance 1e-8 --atol 1e-10)
  ./build/bin/railfreq-timesim "$deck" --out "$out/nonlinear_ref" "${tight[@]}" >/dev/null
  ./build/bin/railfreq-timesim "$deck" --out "$out/linear_ref" --linear-contact "${tight[@]}" >/dev/null
  echo "max |lateral - reference at rtol 1e-8, atol 1e-10 m|: nonlinear $(deviation nonlinear nonlinear_ref) mm," \
       "linear $(deviation linear linear_ref) mm"
fi
