#!/usr/bin/env python3
"""Re-runs every reproducer of ../shared/robustness (issue 15) against build/bin and checks
the documented outcome: exit code, a message that names the card/option, and a time bound.

usage: python3 tests/robustness/run_reproducers.py [--bin build/bin] [--shared DIR]
           [--markdown FILE] [--sanitized]
Run from the project root. Exit 0 when every case meets its expectation, 1 otherwise, 77
(skipped) when the reproducer folder is absent. Memory is capped at 3 GB per case
(RLIMIT_AS) and every case at 20 s, so a regression shows up as a failure, not as a hang.
"""
import argparse
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

TIME_LIMIT_S = 20.0   # a case that runs longer has regressed (the goal is 1-2 s)
SLOW_S = 2.0          # reported as slow in the table
MEMORY_CAP = 3 << 30  # bytes of address space per case


SANITIZED = False     # --sanitized: ASan binaries (their shadow memory needs terabytes of
                      # address space, so the cap is ASan's hard_rss_limit_mb, not RLIMIT_AS)


def cap_memory():
    if not SANITIZED:
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))


def run(argv, cwd, timeout=None, stdin=None):
    timeout = timeout or TIME_LIMIT_S
    start = time.monotonic()
    try:
        p = subprocess.run(argv, cwd=cwd, stdin=stdin, stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, timeout=timeout, preexec_fn=cap_memory)
        rc, err = p.returncode, p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired as e:
        rc, err = "timeout", (e.stderr or b"").decode("utf-8", "replace")
    return rc, err, time.monotonic() - start


def first_line(err):
    lines = [l for l in err.splitlines() if l.strip() and not l.startswith("sweep:")]
    return lines[0][:160] if lines else ""


class Case:
    def __init__(self, name, argv, rc, pattern=None, check=None, setup=None):
        self.name, self.argv, self.rc, self.pattern = name, argv, rc, pattern
        self.check, self.setup = check, setup


def cases(B, I, R):
    sw = f"{I}/stability/suspended_wheelset.deck"
    yaw = f"{I}/timesim/bogie_yaw_dampers.deck"
    rail = f"{I}/contact/SUIC519A.dat"
    contact = ["--rail", rail, "--gauge", "1435.16", "--gauge-reference", "origin",
               "--inclination", "0", "--roll", "ignore"]
    no_staging = lambda d: not [f for f in os.listdir(d) if ".staging" in f]
    return [
        # 1 crashes
        Case("block_wheelsets", [f"{B}/railfreq-stability", sw, "--block-wheelsets", "--out", "o"], {1}, r"--block-wheelsets"),
        Case("all_blocked_stability", [f"{B}/railfreq-stability", f"{R}/all_dofs_blocked_segfault.deck", "--out", "o"], {2}, r"\.deck:\d+:\d+"),
        Case("all_blocked_timesim", [f"{B}/railfreq-timesim", f"{R}/all_dofs_blocked_segfault.deck", "--duration", "0.5", "--out", "o"], {2}, r"\.deck:\d+:\d+"),
        Case("all_blocked_sweep", [f"{B}/railfreq-sweep", f"{R}/all_dofs_blocked_sweep.deck", "--param", "lam=0.1,0.2", "--out", "o"], {2}, r"\.deck:\d+:\d+"),
        Case("all_blocked_psd", [f"{B}/railfreq-psd", f"{R}/all_dofs_blocked_psd.deck", "--out", "o"], {2}, r"\.deck:\d+:\d+"),
        Case("deep_include_full", [f"{B}/railfreq-full", "deep.deck", "--out", "o"], {2}, r"INCLUDE", setup="deep"),
        Case("deep_include_stability", [f"{B}/railfreq-stability", "deep.deck", "--out", "o"], {2}, r"INCLUDE", setup="deep"),
        # 2-3 memory and time
        Case("tolerance_1e-14", [f"{B}/railfreq-stability", f"{R}/stability_tolerance_1e-14_hang.deck", "--out", "o"], {0, 2}, r"TOLERANCE"),
        Case("tolerance_1e-14_sweep", [f"{B}/railfreq-sweep", f"{R}/stability_tolerance_1e-14_sweep.deck", "--param", "lam=0.2,0.3", "--threads", "2", "--out", "o"], {0, 2}, r"TOLERANCE"),
        Case("critical_1e6_points", [f"{B}/railfreq-stability", f"{R}/stability_critical_1e6_points_hang.deck", "--out", "o"], {2}, r"CRITICAL"),
        Case("speeds_1e6_points", [f"{B}/railfreq-stability", sw, "--speeds", "10:1e6:1", "--out", "o"], {1}, r"--speeds"),
        Case("critical_option_1e6_points", [f"{B}/railfreq-stability", sw, "--critical", "10:1e6:1", "--out", "o"], {1}, r"--critical"),
        Case("shift_1e308", [f"{B}/railfreq-timesim", f"{R}/timesim_shift_amplitude_1e308_hang.deck", "--out", "o"], {2}, r"SHIFT"),
        Case("speed_ramp_1e308", [f"{B}/railfreq-timesim", yaw, "--speed-ramp", "70:1e308", "--out", "o"], {1}, r"--speed-ramp"),
        Case("contact_scaled_1e6", [f"{B}/railfreq-contact", "--wheel", f"{R}/contact_wheel_xy_scaled_1e6_oom.dat", *contact, "--out", "o"], {2}, r"contact_wheel_xy_scaled_1e6_oom\.dat"),
        Case("contact_outlier_bad_alloc", [f"{B}/railfreq-contact", "--wheel", f"{R}/contact_wheel_outlier_bad_alloc.dat", *contact, "--out", "o"], {2}, r"contact_wheel_outlier_bad_alloc\.dat:\d+"),
        Case("contact_outlier_y1e5", [f"{B}/railfreq-contact", "--wheel", f"{R}/contact_wheel_one_point_y100000.dat", *contact, "--out", "o"], {2}, r"contact_wheel_one_point_y100000\.dat:\d+"),
        Case("contact_outlier_hang", [f"{B}/railfreq-contact", "--wheel", f"{R}/contact_wheel_outlier_hang.dat", *contact, "--out", "o"], {2}, r"contact_wheel_outlier_hang\.dat"),
        Case("contact_micrometres", [f"{B}/railfreq-contact", "--wheel", f"{R}/contact_wheel_in_micrometres_slow.dat", *contact, "--out", "o"], {2}, r"mm"),
        Case("contact_sample_step_1e-7", [f"{B}/railfreq-contact", "--wheel", f"{I}/contact/RUIC519A.dat", *contact, "--sample-step", "1e-7", "--out", "o"], {1}, r"--sample-step"),
        Case("lateral_wprof_micrometres", [f"{B}/railfreq-lateral", f"{R}/lateral_wprof_micrometre_hang.deck", "--out", "o"], {2}, r"mm"),
        Case("sweep_1e9_points", [f"{B}/railfreq-sweep", f"{R}/sweep_param.deck", "--param", "lam=0.1:0.3:1000000000", "--out", "o"], {1}, r"--param"),
        Case("timesim_duration_1e6", [f"{B}/railfreq-timesim", yaw, "--duration", "1e6", "--out", "o"], {1, 2}, r"duration|DURATION|OUTPUTSTEP"),
        Case("timesim_duration_nan", [f"{B}/railfreq-timesim", yaw, "--duration", "nan", "--out", "o"], {1}, r"--duration"),
        Case("deck_dev_zero", [f"{B}/railfreq-stability", "/dev/zero", "--out", "o"], {2}, r"/dev/zero"),
        # 4-7 exit codes, messages, outputs
        Case("cli_speed_0", [f"{B}/railfreq-stability", sw, "--speed", "0", "--out", "o"], {1}, r"--speed"),
        Case("cli_unknown_option", [f"{B}/railfreq-full", "--bogus"], {1}, r"--bogus"),
        Case("cli_missing_value", [f"{B}/railfreq-timesim", yaw, "--out"], {1}, r"--out"),
        Case("cli_duration_0", [f"{B}/railfreq-timesim", yaw, "--duration", "0"], {1}, r"--duration"),
        Case("sweep_unknown_param", [f"{B}/railfreq-sweep", f"{R}/sweep_param.deck", "--param", "foo=1,2,3", "--out", "o"], {1}, r"foo"),
        Case("timesim_title_not_utf8", [f"{B}/railfreq-timesim", f"{R}/timesim_title_invalid_utf8.deck", "--duration", "0.5", "--out", "o"], {2}, r"\.deck:\d+:\d+.*UTF-8"),
        Case("critical_step_location", [f"{B}/railfreq-stability", f"{R}/stability_critical_tiny_step_wrong_location.deck", "--out", "o"], {2}, r"\.deck:([2-9]|\d\d+):\d+.*CRITICAL"),
        Case("speeds_option_not_deck_error", [f"{B}/railfreq-stability", sw, "--speeds", "10:20:1e-9", "--out", "o"], {1}, r"--speeds"),
        Case("full_W2_1e308", [f"{B}/railfreq-full", f"{R}/full_W2_1e308_rc1_no_location.deck", "--out", "o"], {2}, r"\.deck:\d+:\d+.*W2"),
        Case("full_freq_denormal", [f"{B}/railfreq-full", f"{R}/full_freq_denormal_inf_hz.deck", "--out", "o"], {2}, r"\.deck:\d+:\d+.*FREQ"),
        Case("psd_speed_1e308", [f"{B}/railfreq-psd", f"{I}/stability/lateral_15dof.deck", "--track", "ERRI:high", "--speed", "1e308", "--out", "o"], {1}, r"--speed"),
        Case("psd_scale_1e308", [f"{B}/railfreq-psd", f"{I}/stability/lateral_15dof.deck", "--track", "ERRI:high,scale=1e308", "--speed", "30", "--out", "o"], {1}, r"scale"),
        Case("contact_ystart_nan", [f"{B}/railfreq-contact", "--delta-r", f"{I}/contact/dr_ce_E4.dat", "--y-start", "nan", "--y-step", "0.1", "--out", "o"], {1, 2}, r"y.start"),
        Case("sweep_boundary_nan", [f"{B}/railfreq-sweep", f"{R}/sweep_param.deck", "--param", "lam=0.1:0.3:3", "--boundary", "nan", "--out", "o"], {1}, r"--boundary"),
        Case("report_unwritable", [f"{B}/railfreq-stability", sw, "--out", "o", "--report", "/proc/x.html"], {1}, r"/proc/x\.html",
             check=lambda d: not os.path.exists(os.path.join(d, "o"))),
        Case("report_empty", [f"{B}/railfreq-stability", sw, "--out", "o", "--report", ""], {1}, r"--report",
             check=lambda d: not os.path.exists(os.path.join(d, "o"))),
        Case("full_utf8_bom", [f"{B}/railfreq-full", f"{R}/full_utf8_bom_rejected.deck", "--out", "o"], {0}, None),
        Case("interrupt_cleans_staging", None, {"signal"}, None, check=no_staging, setup="interrupt"),
    ]


def make_deep_chain(d, n=4000):
    for i in range(n):
        with open(os.path.join(d, f"i{i}.inc"), "w") as f:
            f.write(f"INCLUDE i{i + 1}.inc\n" if i < n - 1 else "UNITS SI\n")
    with open(os.path.join(d, "deep.deck"), "w") as f:
        f.write("INCLUDE i0.inc\n")


def run_interrupt(B, R, d):
    """A FULL run with a large output, SIGTERM once it has started writing (README #19)."""
    deck = os.path.join(d, "bigfreq.deck")
    with open(os.path.join(R, "full_base.deck")) as src, open(deck, "w") as dst:
        for line in src:
            if line.startswith("FREQ"):
                line = "FREQ 0.1 30 10000\n"
            elif line.startswith("BETA"):
                line = "BETA 0.05 0.1 0.2 0.3 0.5 0.7 0.9\n"
            dst.write(line)
    start = time.monotonic()
    p = subprocess.Popen([f"{B}/railfreq-full", deck, "--out", "o"], cwd=d,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, preexec_fn=cap_memory)
    # Wait until the staging directory appears (the write phase, after ~4 s of computing), then
    # interrupt.
    deadline = start + TIME_LIMIT_S
    while time.monotonic() < deadline and p.poll() is None:
        if any(".staging" in f for f in os.listdir(d)):
            break
        time.sleep(0.005)
    if p.poll() is None:
        p.send_signal(signal.SIGTERM)
    try:
        _, err = p.communicate(timeout=TIME_LIMIT_S)
    except subprocess.TimeoutExpired:
        p.kill()
        return "timeout", "", time.monotonic() - start
    rc = p.returncode
    return ("signal" if rc < 0 or rc in (130, 143) else rc), err.decode("utf-8", "replace"), \
        time.monotonic() - start


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="build/bin")
    ap.add_argument("--shared", default="../shared/robustness")
    ap.add_argument("--markdown")
    ap.add_argument("--sanitized", action="store_true",
                    help="the programs are an ASan build (ctest --preset asan)")
    a = ap.parse_args()
    if a.sanitized:
        global SANITIZED, TIME_LIMIT_S
        SANITIZED = True
        # ASan + UBSan run the numerical code ~10x slower (the interrupt case computes for
        # ~3 s in a release build before it writes): the time bound, not the goal, scales.
        TIME_LIMIT_S *= 8
        # The same 3 GB, enforced by ASan; a refused allocation throws std::bad_alloc as it
        # does under RLIMIT_AS (allocator_may_return_null), instead of aborting.
        os.environ["ASAN_OPTIONS"] = (os.environ.get("ASAN_OPTIONS", "") +
                                      f":hard_rss_limit_mb={MEMORY_CAP >> 20}"
                                      ":allocator_may_return_null=1").lstrip(":")
    B, I, R = os.path.abspath(a.bin), os.path.abspath("inputs"), os.path.abspath(a.shared)
    if not os.path.isdir(R):
        print(f"skipped: no reproducer folder {R}")
        return 77
    rows, failures = [], 0
    for c in cases(B, I, R):
        d = tempfile.mkdtemp(prefix="rf_repro_")
        try:
            if c.setup == "deep":
                make_deep_chain(d)
            if c.setup == "interrupt":
                rc, err, t = run_interrupt(B, R, d)
            else:
                rc, err, t = run(c.argv, d)
            ok = rc in c.rc and t < TIME_LIMIT_S
            if ok and c.pattern and not re.search(c.pattern, err):
                ok = False
            if ok and c.check and not c.check(d):
                ok = False
            failures += not ok
            rows.append((c.name, rc, t, "ok" if ok else "FAIL", first_line(err)))
            print(f"{'ok  ' if ok else 'FAIL'} {c.name:32s} rc={rc!s:8s} t={t:5.2f}s"
                  f"{' SLOW' if t > SLOW_S else ''}  {first_line(err)}", flush=True)
        finally:
            shutil.rmtree(d, ignore_errors=True)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write("| case | exit | time (s) | result | message |\n|---|---|---|---|---|\n")
            for n, rc, t, res, msg in rows:
                f.write(f"| {n} | {rc} | {t:.2f} | {res} | {msg.replace('|', '/')} |\n")
    print(f"{len(rows) - failures}/{len(rows)} reproducers meet their expectation")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
