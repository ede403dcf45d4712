#!/usr/bin/env bash
# Issue 16, goal 5: the finite-element discrete-support track (track::DiscreteRailModel) at
# three sizes, 100 frequencies each (20–2000 Hz), single thread; one process per size and
# method (bench/track_fe_scaling.cc), so each peak RSS (getrusage ru_maxrss) is its own.
# Methods: band (kBandLu, the default), sparse (UMFPACK, one symbolic analysis per sweep),
# previous (UMFPACK symbolic + numeric at every frequency: the path before this goal), and
# dense (Eigen LU of the dense D(ω), at a small size only: n² memory, n³ time).
# Prints wall time, peak memory, the ratios measured in this run, the agreement of the
# methods' receptances, and the growth exponent p of time ∝ DOFs^p (least squares over the
# three sizes). A benchmark, not a test: no thresholds.
#   bench/track_fe_scaling.sh [SIZES...]   (default 5000 20000 50000)
set -euo pipefail
cd "$(dirname "$0")/.."
sizes=("$@")
[[ ${#sizes[@]} -gt 0 ]] || sizes=(5000 20000 50000)
cmake --preset release -DRAILFREQ_BUILD_BENCH=ON >/dev/null
cmake --build --preset release --target railfreq_track_fe_scaling >/dev/null
bin=./build/railfreq_track_fe_scaling
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for n in "${sizes[@]}"; do
  for m in band sparse previous; do "$bin" "$n" 100 "$m" >>"$out"; done
done
small=1000   # dense: 16 n² bytes and (8/3) n³ flops per frequency; 10 frequencies
"$bin" "$small" 10 dense >>"$out"
"$bin" "$small" 10 band >>"$out"
echo "FE discrete-support track, 100 frequencies, 1 thread ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'))"
python3 - "$out" <<'PY'
import json, math, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
def h(r): return [complex(*z) for z in r["h"]]
def diff(a, b):   # largest |Δ| over the sampled receptances, relative to the largest |H|
    ha, hb = h(a), h(b)
    return max(abs(x - y) for x, y in zip(ha, hb)) / max(abs(y) for y in hb)
by = {}
for r in runs: by[(r["method"], r["dofs"], r["frequencies"])] = r
big = sorted({r["dofs"] for r in runs if r["frequencies"] == 100})
print(f"{'DOFs':>7} {'length':>9} {'method':>9} {'build s':>8} {'solve s':>8} {'total s':>8}"
      f" {'peak MB':>8} {'ms/freq':>8} {'x band':>7} {'vs band':>8}")
for n in big:
    b = by[("band", n, 100)]
    for m in ("band", "sparse", "previous"):
        r = by[(m, n, 100)]
        print(f"{n:7d} {r['length_m']:8.1f}m {m:>9} {r['build_s']:8.3f} {r['solve_s']:8.3f}"
              f" {r['total_s']:8.3f} {r['peak_rss_mb']:8.1f} {1e3*r['solve_s']/100:8.2f}"
              f" {r['total_s']/b['total_s']:7.2f} {diff(r, b):8.1e}")
d = [r for r in runs if r["method"] == "dense"][0]
bs = by[("band", d["dofs"], d["frequencies"])]
print(f"{d['dofs']:7d} {d['length_m']:8.1f}m {'dense':>9} {d['build_s']:8.3f} {d['solve_s']:8.3f}"
      f" {d['total_s']:8.3f} {d['peak_rss_mb']:8.1f} {1e3*d['solve_s']/d['frequencies']:8.2f}"
      f" (10 frequencies; band there: {1e3*bs['solve_s']/bs['frequencies']:.2f} ms/freq,"
      f" dense/band per frequency {d['solve_s']/bs['solve_s']:.0f}, agreement {diff(d, bs):.1e})")
def exponent(m, key):
    xs = [math.log(n) for n in big]; ys = [math.log(by[(m, n, 100)][key]) for n in big]
    mx, my = sum(xs)/len(xs), sum(ys)/len(ys)
    return sum((x-mx)*(y-my) for x, y in zip(xs, ys)) / sum((x-mx)**2 for x in xs)
if len(big) >= 2:
    for m in ("band", "sparse", "previous"):
        print(f"growth {m:>9}: time ∝ DOFs^{exponent(m, 'total_s'):.2f}")
    # Memory per DOF: the slope of the peak RSS between the smallest and largest size.
    lo, hi = by[("band", big[0], 100)], by[("band", big[-1], 100)]
    print(f"band peak memory: {(hi['peak_rss_mb']-lo['peak_rss_mb'])*1024*1024/(hi['dofs']-lo['dofs']):.0f} "
          f"bytes per DOF (slope {big[0]}..{big[-1]}); dense would need 16 n² = "
          f"{16*big[-1]**2/2**30:.0f} GiB for one D(ω) at {big[-1]} DOFs")
PY
