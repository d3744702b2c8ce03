#!/usr/bin/env python3
"""The largest step each shipped flight can take: every summary figure within the stated
tolerance of the same flight at dt = 1e-4 s.

    python3 tools/step_study.py WISE [NAME ...] [--check] [--dt DT ...]

Tolerances (against dt = 1e-4): times 5 ms, heights (keys with height, clearances) 1 cm, other
distances 0.1 m, speeds 0.01 m/s, angles (heading, bank, sideslip, pitch) 0.25 deg,
turn rates 0.01 deg/s. Without --check it
flies each scenario at each candidate step and prints the largest that passes, and every one
smaller that also passes. With --check it flies each at the step its file gives and fails when a
figure is outside its tolerance: what make check runs, so that a faster default never buys a
different answer silently; and the RK45 settings the benchmarks quote (RK45_QUOTED) the same way.
"""
import json
import math
import subprocess
import sys

# RK45 settings that docs/benchmarks.md quotes for a flight (--set keys): --check flies them too
RK45_QUOTED = {
    "takeoff": (("run.integrator=rk45", "run.rtol=1e-5", "run.max_step=0.2"),
                ("run.integrator=rk45", "run.rtol=5e-6", "run.max_step=0.4")),
}
CANDIDATES = (0.001, 0.002, 0.004, 0.005, 0.008, 0.01, 0.0125, 0.02, 0.025, 0.04, 0.05, 0.1)
REFERENCE = 1e-4


def tolerance(label, unit):
    if unit == "s":
        return 5e-3
    if unit == "m":
        return 0.01 if "height" in label or "clearance" in label else 0.1
    if unit == "m/s":
        return 0.01
    if unit == "deg":
        return 0.25
    if unit == "deg/s":
        return 0.01
    return None


def fly(wise, name, dt=None, sets=()):
    cmd = [wise, "run", name, "--json"] + (["--set", "run.dt=%r" % dt] if dt else [])
    for s in sets:
        cmd += ["--set", s]
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode not in (0, 1):
        raise SystemExit("step_study: %s: %s" % (" ".join(cmd), out.stderr.strip()))
    d = json.loads(out.stdout)
    # each figure by its stable key (liftoff_time, height_at_31): labels may be reworded
    return {l["key"]: (l["value"], l["unit"]) for l in d["summary"]}, d["run_status"]


def compare(ref, got):
    """The figures outside their tolerance: [(label, ref, got, tol)]."""
    bad = []
    for label, (v0, unit) in ref.items():
        tol = tolerance(label, unit)
        if tol is None or label not in got:
            continue
        v1 = got[label][0]
        if v0 is None or v1 is None:
            if (v0 is None) != (v1 is None):
                bad.append((label, v0, v1, tol))
            continue
        if label in ("end_heading",):  # an angle on a circle
            diff = abs((v1 - v0 + 180.0) % 360.0 - 180.0)
        else:
            diff = abs(v1 - v0)
        if not diff <= tol:
            bad.append((label, v0, v1, tol))
    return bad


def file_dt(wise, name):
    text = subprocess.run([wise, "show", name], capture_output=True, text=True, check=True).stdout
    for line in text.splitlines():
        k, _, v = line.partition("=")
        if k.strip() == "dt":
            return float(v.split("#")[0])
    return 1e-3


def main():
    args = sys.argv[1:]
    if not args:
        raise SystemExit(__doc__)
    wise, check = args[0], "--check" in args
    names = [a for a in args[1:] if not a.startswith("--")]
    if not names:
        lines = subprocess.run([wise, "scenarios"], capture_output=True, text=True, check=True).stdout.splitlines()
        names = [l.split()[0] for l in lines if l.startswith("  ")]
    fails = 0
    for name in names:
        ref, st = fly(wise, name, REFERENCE)
        if check:
            dt = file_dt(wise, name)
            bad = compare(ref, fly(wise, name)[0])
            for label, v0, v1, tol in bad:
                print("step-check: %s at dt %g: %s = %s, at dt 1e-4 %s (tolerance %g)" % (name, dt, label, v1, v0, tol))
            fails += len(bad)
            print("step-check: %-16s dt %-7g every figure within tolerance of dt 1e-4%s" % (
                name, dt, "" if not bad else ": NO"))
            for sets in RK45_QUOTED.get(name, ()):
                what = " ".join(s.split(".", 1)[1] for s in sets)
                bad = compare(ref, fly(wise, name, None, sets)[0])
                for label, v0, v1, tol in bad:
                    print("step-check: %s with %s: %s = %s, at dt 1e-4 %s (tolerance %g)" % (name, what, label, v1, v0, tol))
                fails += len(bad)
                print("step-check: %-16s %s: every figure within tolerance of dt 1e-4%s" % (
                    name, what, "" if not bad else ": NO"))
            continue
        passing = []
        for dt in CANDIDATES:
            bad = compare(ref, fly(wise, name, dt)[0])
            passing.append((dt, bad))
        best = 0
        for dt, bad in passing:
            if bad:
                break
            best = dt
        worst = ", ".join("%s %s" % (dt, "ok" if not bad else "fails on " + bad[0][0]) for dt, bad in passing)
        print("%-16s largest step within tolerance: %g s  (%s)" % (name, best, worst))
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
