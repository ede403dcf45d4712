#!/usr/bin/env bash
# Issue 16, goal 1: the linear critical speed of the Manchester vehicle 1 (the embedded deck
# of railfreq-stability) by the new method (--critical-method track) and the old one (scan),
# run alternately in the same session, RUNS times each; prints the median wall seconds of
# results.json's timings_s phases (critical_speed, sweep, setup, total), the ratio old/new,
# and both critical speeds with their modes. Then one point of railfreq-sweep
# --quantity critical_speed by each method (wall time of the process). A benchmark, not a
# test: no thresholds.   bench/critical_speed.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
cmake --build --preset release --target railfreq-stability railfreq-sweep >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for i in $(seq "$runs"); do
  for m in scan track; do
    ./build/bin/railfreq-stability --critical-method "$m" --out "$out/$m-$i" >/dev/null
  done
done
deck=inputs/stability/manchester_vehicle1.deck
for m in scan track; do
  for i in $(seq "$runs"); do
    s=$(date +%s.%N)
    ./build/bin/railfreq-sweep "$deck" --param "kpx=31.391e6" --critical-method "$m" -j 1 \
      --out "$out/sweep-$m-$i" >/dev/null
    echo "$(date +%s.%N) - $s" | bc >>"$out/sweep-$m.txt"
  done
done
python3 - "$out" "$runs" <<'PY'
import json, statistics, sys
out, runs = sys.argv[1], int(sys.argv[2])
def load(m):
    return [json.load(open(f"{out}/{m}-{i}/results.json")) for i in range(1, runs + 1)]
old, new = load("scan"), load("track")
print(f"Manchester vehicle 1, railfreq-stability (embedded deck), median of {runs} runs each, wall s")
print(f"{'phase':16s} {'scan (old)':>11s} {'track (new)':>12s} {'old/new':>8s}")
for phase in ("critical_speed", "sweep", "setup", "total"):
    o = statistics.median(r["timings_s"][phase] for r in old)
    n = statistics.median(r["timings_s"][phase] for r in new)
    print(f"{phase:16s} {o:11.4f} {n:12.4f} {o / n:8.2f}")
for name, r in (("scan", old[0]), ("track", new[0])):
    c = r["critical_mode"]
    print(f"V_crit {name:5s} = {r['critical_speed_mps']:.5f} m/s, {c['frequency_hz']:.5f} Hz, {c['label']}")
def sweep(m):
    return statistics.median(float(x) for x in open(f"{out}/sweep-{m}.txt"))
o, n = sweep("scan"), sweep("track")
print(f"railfreq-sweep, one critical-speed point (process wall s): scan {o:.3f}, track {n:.3f}, old/new {o / n:.2f}")
PY
