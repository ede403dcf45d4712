#!/usr/bin/env python3
"""railfreq-stability --export-matrices against scipy (ctest ExportMatricesTest.*).

Runs railfreq-stability on a deck with --export-matrices, reads M, C and K with
scipy.io.mmread, forms the first-order state matrix of M q'' + C q' + K q = 0 (massless DOFs,
the zero rows of M, as first-order states) and checks that its eigenvalues, computed by
numpy's LAPACK, are the ones railfreq writes to results.json at the design speed (modes and
real_roots, with their conjugates): each matched to its nearest within 1e-9 of max|lambda|,
both ways, and as many of them. railfreq reports the zero roots (|lambda| < 1e-8 max|lambda|,
free drift split by round-off) as exactly 0: those are matched within that bound instead.

usage: export_matrices_test.py --bin BUILD/bin --deck {embedded|series}
  embedded  the embedded Manchester benchmark vehicle 1 (no deck argument)
  series    the suspended wheelset of inputs/stability with a series damper (a massless node)
Exit 0 on success, 1 on a mismatch, 77 (skipped) without numpy or scipy.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
    import scipy.io
except ImportError as e:
    print(f"skipped: needs numpy and scipy (apt-get install python3-numpy python3-scipy): {e}")
    sys.exit(77)

REL_TOL = 1e-9      # of max|lambda|, the brief's agreement
ZERO_TOL = 1e-8     # railfreq's zero-root bound (studies/stability_study.h)
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def state_matrix(M, C, K):
    """A of x' = A x, x = [q1; q1'; q0]: q1 the DOFs with mass, q0 the massless ones
    (C00 q0' = -(C01 q1' + K01 q1 + K00 q0))."""
    n = M.shape[0]
    massless = np.array([not M[i, :].any() for i in range(n)])
    assert not M[:, massless].any(), "a massless DOF with a mass coupling"
    i1, i0 = np.where(~massless)[0], np.where(massless)[0]
    n1, n0 = len(i1), len(i0)
    sub = lambda X, r, c: X[np.ix_(r, c)]
    M11 = sub(M, i1, i1)
    # q0' = G1 q1 + G2 q1' + G3 q0
    if n0:
        C00inv = np.linalg.inv(sub(C, i0, i0))
        G1 = -C00inv @ sub(K, i0, i1)
        G2 = -C00inv @ sub(C, i0, i1)
        G3 = -C00inv @ sub(K, i0, i0)
    else:
        G1, G2, G3 = (np.zeros((0, n1)), np.zeros((0, n1)), np.zeros((0, 0)))
    C10, K10 = sub(C, i1, i0), sub(K, i1, i0)
    Minv = np.linalg.inv(M11)
    A = np.zeros((2 * n1 + n0, 2 * n1 + n0))
    A[:n1, n1:2 * n1] = np.eye(n1)
    A[n1:2 * n1, :n1] = -Minv @ (sub(K, i1, i1) + C10 @ G1)
    A[n1:2 * n1, n1:2 * n1] = -Minv @ (sub(C, i1, i1) + C10 @ G2)
    A[n1:2 * n1, 2 * n1:] = -Minv @ (K10 + C10 @ G3)
    A[2 * n1:, :n1] = G1
    A[2 * n1:, n1:2 * n1] = G2
    A[2 * n1:, 2 * n1:] = G3
    return A


def railfreq_eigenvalues(results):
    lam = []
    for m in results["modes"] + results["real_roots"]:
        z = complex(m["eigenvalue_re"], m["eigenvalue_im"])
        lam.append(z)
        if z.imag > 0:
            lam.append(z.conjugate())
    return np.array(lam)


def check(results, export_dir):
    with open(os.path.join(export_dir, "speeds.csv")) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 1, rows
    assert float(rows[0]["speed_mps"]) == results["design_speed_mps"], rows[0]
    read = lambda name: scipy.io.mmread(os.path.join(export_dir, rows[0][name])).toarray()
    M, C, K = read("M"), read("C"), read("K")
    with open(os.path.join(export_dir, "dofs.csv")) as f:
        dofs = list(csv.DictReader(f))
    assert len(dofs) == M.shape[0] == results["num_dofs"], (len(dofs), M.shape)
    assert all(d["unit"] in ("m", "rad") for d in dofs)
    ours = np.linalg.eigvals(state_matrix(M, C, K))
    theirs = railfreq_eigenvalues(results)
    scale = max(abs(ours).max(), abs(theirs).max())
    failures = []
    ours_nonzero = ours[abs(ours) >= ZERO_TOL * scale]
    theirs_nonzero = theirs[theirs != 0]
    if len(ours_nonzero) != len(theirs_nonzero):
        failures.append(f"{len(ours_nonzero)} nonzero eigenvalues from scipy, "
                        f"{len(theirs_nonzero)} from railfreq")
    worst = 0.0
    for a, b, who in ((theirs, ours, "railfreq"), (ours_nonzero, theirs, "scipy")):
        for z in a:
            d = abs(b - z).min()
            tol = (ZERO_TOL if z == 0 else REL_TOL) * scale
            worst = max(worst, d / scale) if z != 0 else worst
            if d > tol:
                failures.append(f"{who} eigenvalue {z:.10g}: nearest on the other side at "
                                f"{d:.3g} (> {tol:.3g})")
    print(f"{len(theirs)} eigenvalues (with conjugates), {M.shape[0]} DOFs, max|lambda| "
          f"{scale:.6g} 1/s; worst distance {worst:.3g} of max|lambda| (limit {REL_TOL:g})")
    return failures


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--deck", choices=("embedded", "series"), required=True)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="railfreq_export_") as tmp:
        argv = [os.path.join(args.bin, "railfreq-stability")]
        if args.deck == "series":
            deck = os.path.join(tmp, "series.deck")
            with open(os.path.join(SOURCE, "inputs/stability/suspended_wheelset.deck")) as f:
                text = f.read()
            with open(deck, "w") as f:
                f.write(text + "SERIES yd A=GROUND B=ws AXIS=y C=2.0e4 K=1.0e6\n")
            argv.append(deck)
        argv += ["--out", os.path.join(tmp, "out"), "--export-matrices", os.path.join(tmp, "m")]
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if p.returncode != 0:
            print(p.stderr)
            return 1
        with open(os.path.join(tmp, "out", "results.json")) as f:
            results = json.load(f)
        failures = check(results, os.path.join(tmp, "m"))
    for line in failures:
        print("FAIL:", line)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
