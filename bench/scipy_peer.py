#!/usr/bin/env python3
"""Issue 16, the peer benchmark: the linear critical speed of the Manchester vehicle 1 (the
embedded deck of railfreq-stability) by a plain scipy scan of railfreq's own matrices,
against railfreq-stability itself.

1. railfreq-stability (embedded deck, --critical-method track and scan) for its critical
   speed and results.json's timings_s; the scan range V1:V2:dV is its critical_range_mps
   (the deck's CRITICAL card: 5:120:1, 116 speeds).
2. railfreq-stability --export-matrices --export-speeds V1:V2:dV: M, C, K at every speed of
   that scan (Matrix Market, read with scipy.io.mmread; reading is timed apart).
3. The peer: per speed the first-order state matrix of M q'' + C q' + K q = 0 (massless DOFs
   as first-order states) and scipy.linalg.eig with right eigenvectors (railfreq needs them
   too, for its mode tracking); g(V) = the largest Re(lambda) of the oscillatory eigenvalues
   (|Im lambda| > 2 pi 0.01 rad/s: railfreq's min_frequency_hz, which also leaves out the zero
   roots of free drift). The first scan interval where g goes from <= 0 to > 0 is refined by
   bisection on g to --tolerance (default 0.01 m/s, the deck's TOLERANCE), with M, C, K at
   the midpoints from C(V) = C0 + C1/V + V C2 (likewise M, K) fitted to the 116 exported
   speeds, used only when that fit reproduces every exported matrix to 1e-12 of its largest
   entry; else the crossing is interpolated linearly in the interval (and says so).
A benchmark, not a test: it prints wall times and both critical speeds, no thresholds.

usage: python3 bench/scipy_peer.py [--bin build/bin] [--tolerance 0.01] [--keep DIR]
Needs numpy and scipy (Debian: apt-get install -y python3-numpy python3-scipy); installs
nothing itself. bench/scipy_peer.sh finds a python3 that has them.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
    import scipy
    import scipy.io
    import scipy.linalg
except ImportError as e:
    sys.exit(f"bench/scipy_peer.py needs numpy and scipy ({e}); on Debian: "
             "apt-get install -y python3-numpy python3-scipy (or run bench/scipy_peer.sh, "
             "which looks for a python3 that has them)")

MIN_FREQUENCY_HZ = 0.01   # railfreq's CriticalSpeedOptions::min_frequency_hz
FIT_TOL = 1e-12           # relative residual of the C0 + C1/V + V C2 fit to use it


def run(argv):
    start = time.perf_counter()
    p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(argv)} failed ({p.returncode}):\n{p.stderr}")
    return time.perf_counter() - start


def state_matrix(M, C, K):
    """A of x' = A x, x = [q1; q1'; q0]: q0 the massless DOFs (zero rows of M),
    C00 q0' = -(C01 q1' + K01 q1 + K00 q0)."""
    massless = ~M.any(axis=1)
    i1, i0 = np.where(~massless)[0], np.where(massless)[0]
    n1, n0 = len(i1), len(i0)
    sub = lambda X, r, c: X[np.ix_(r, c)]
    if n0:
        C00inv = np.linalg.inv(sub(C, i0, i0))
        G = -C00inv @ np.hstack([sub(K, i0, i1), sub(C, i0, i1), sub(K, i0, i0)])
    else:
        G = np.zeros((0, 2 * n1))
    Minv = np.linalg.inv(sub(M, i1, i1))
    C10, K10 = sub(C, i1, i0), sub(K, i1, i0)
    lower = -Minv @ (np.hstack([sub(K, i1, i1), sub(C, i1, i1), K10]) + C10 @ G)
    top = np.hstack([np.zeros((n1, n1)), np.eye(n1), np.zeros((n1, n0))])
    return np.vstack([top, lower, G])


def max_oscillatory_real_part(M, C, K):
    w, _ = scipy.linalg.eig(state_matrix(M, C, K), right=True)
    osc = w[np.abs(w.imag) > 2 * np.pi * MIN_FREQUENCY_HZ]
    return osc.real.max()


def fit_speed_structure(speeds, mats):
    """X(V) = X0 + X1/V + V X2 by least squares over the speeds; returns (coefficients,
    worst relative residual)."""
    V = np.asarray(speeds)
    basis = np.column_stack([np.ones_like(V), 1.0 / V, V])
    Y = np.stack([m.ravel() for m in mats])
    coef, *_ = np.linalg.lstsq(basis, Y, rcond=None)
    resid = np.abs(basis @ coef - Y).max() / max(np.abs(Y).max(), 1e-300)
    return coef, resid


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default="build/bin")
    ap.add_argument("--tolerance", type=float, default=0.01, help="bisection width, m/s")
    ap.add_argument("--keep", help="keep the exported matrices and outputs in this directory")
    args = ap.parse_args()
    exe = os.path.join(args.bin, "railfreq-stability")
    work = args.keep or tempfile.mkdtemp(prefix="railfreq_scipy_peer_")
    os.makedirs(work, exist_ok=True)

    # 1. railfreq itself.
    rf = {}
    for method in ("track", "scan"):
        wall = run([exe, "--critical-method", method, "--out", os.path.join(work, method)])
        with open(os.path.join(work, method, "results.json")) as f:
            rf[method] = (json.load(f), wall)
    res = rf["track"][0]
    v1, v2, dv = res["critical_range_mps"]

    # 2. The matrices at every scan speed.
    export_dir = os.path.join(work, "matrices")
    export_wall = run([exe, "--out", os.path.join(work, "export"), "--export-matrices", export_dir,
                       "--export-speeds", f"{v1!r}:{v2!r}:{dv!r}"])
    with open(os.path.join(work, "export", "results.json")) as f:
        export_s = json.load(f)["timings_s"]["export"]
    t = time.perf_counter()
    with open(os.path.join(export_dir, "speeds.csv")) as f:
        rows = list(csv.DictReader(f))
    load = lambda row, m: scipy.io.mmread(os.path.join(export_dir, row[m])).toarray()
    speeds = [float(r["speed_mps"]) for r in rows]
    systems = [tuple(load(r, m) for m in ("M", "C", "K")) for r in rows]
    read_s = time.perf_counter() - t

    # 3. The peer scan: one eig with vectors per speed.
    per_speed, g = [], []
    for M, C, K in systems:
        t = time.perf_counter()
        g.append(max_oscillatory_real_part(M, C, K))
        per_speed.append(time.perf_counter() - t)
    scan_s = sum(per_speed)
    bracket = next((k for k in range(len(g) - 1) if g[k] <= 0.0 < g[k + 1]), None)
    fits = [fit_speed_structure(speeds, [s[i] for s in systems]) for i in range(3)]
    worst_fit = max(r for _, r in fits)
    n = systems[0][0].shape[0]
    at = lambda v: tuple((np.array([1.0, 1.0 / v, v]) @ c).reshape(n, n) for c, _ in fits)
    bisections, bisect_s, how = 0, 0.0, ""
    v_crit = None
    if g[0] > 0.0:
        how = "unstable at the lowest speed"
    elif bracket is None:
        how = "no crossing in the range"
    elif worst_fit <= FIT_TOL:
        lo, hi = speeds[bracket], speeds[bracket + 1]
        t = time.perf_counter()
        while hi - lo > args.tolerance:
            mid = 0.5 * (lo + hi)
            if max_oscillatory_real_part(*at(mid)) > 0.0:
                hi = mid
            else:
                lo = mid
            bisections += 1
        bisect_s = time.perf_counter() - t
        v_crit = 0.5 * (lo + hi)
        how = f"bisection, {bisections} eigs on M, C, K(V) = X0 + X1/V + V X2"
    else:
        lo, hi = speeds[bracket], speeds[bracket + 1]
        v_crit = lo + (hi - lo) * (-g[bracket]) / (g[bracket + 1] - g[bracket])
        how = f"linear interpolation (the fit misses by {worst_fit:.2g}: no bisection)"

    print(f"scipy peer scan: Manchester vehicle 1 (embedded deck), {len(speeds)} speeds "
          f"{v1:g}..{v2:g} m/s step {dv:g}, {n} DOFs (state matrix "
          f"{state_matrix(*systems[0]).shape[0]}), numpy {np.__version__}, scipy {scipy.__version__}")
    print(f"  scipy.linalg.eig with vectors, per speed: median {statistics.median(per_speed) * 1e3:.2f} ms, "
          f"min {min(per_speed) * 1e3:.2f} ms, max {max(per_speed) * 1e3:.2f} ms")
    print(f"  scan {scan_s:.3f} s + bisection {bisect_s:.3f} s ({bisections} eigs) = "
          f"{scan_s + bisect_s:.3f} s; reading the .mtx files {read_s:.3f} s "
          f"(railfreq's export of them {export_s:.3f} s, its run {export_wall:.2f} s)")
    print(f"  fit C0 + C1/V + V C2 of M, C, K over the scan: worst residual {worst_fit:.2g} of the largest entry")
    print(f"  V_crit scipy    = {v_crit if v_crit is None else f'{v_crit:.5f}'} m/s ({how})")
    for method in ("track", "scan"):
        r, wall = rf[method]
        ts = r["timings_s"]
        c = r["critical_speed_mps"]
        print(f"  V_crit railfreq = {c if c is None else f'{c:.5f}'} m/s (--critical-method {method}): "
              f"critical_speed {ts['critical_speed']:.3f} s, total {ts['total']:.3f} s, process {wall:.2f} s")
    if v_crit is not None and res["critical_speed_mps"] is not None:
        print(f"  difference scipy - railfreq (track): {v_crit - res['critical_speed_mps']:+.4f} m/s")
    if not args.keep:
        import shutil
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
