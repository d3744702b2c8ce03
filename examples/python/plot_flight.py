#!/usr/bin/env python3
"""Draws the thesis' figures for one of its flights as PNG files.

    python3 examples/python/plot_flight.py takeoff [--out DIR] [--force]

CASE is a shipped scenario (takeoff, cruise, turn, turn-open-loop, landing, landing-planing) or a
scenario file. Writes into DIR (default build/plots/CASE): controls, V and Cv, H and distance,
alpha and gamma, theta, the aerodynamic and hydrodynamic forces and moments, the x-force
balance (thesis Figure 4.10), and for a turn its ground track. Existing files are kept unless
--force. Needs matplotlib (Debian: python3-matplotlib).
"""
import argparse
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "bindings", "python"))
import wise  # noqa: E402

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_flight: matplotlib is needed (Debian: apt-get install python3-matplotlib)")


def figure(rows, title):
    fig, axes = plt.subplots(rows, 1, figsize=(7, 2.2 * rows + 0.6), sharex=True)
    axes = axes if rows > 1 else [axes]
    fig.suptitle(title)
    return fig, axes


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case")
    ap.add_argument("--out")
    ap.add_argument("--force", action="store_true")
    args = ap.parse_args()
    names = wise.Scenario.builtin_names()
    try:
        sc = wise.Scenario(args.case) if args.case in names else wise.Scenario(path=args.case)
    except wise.WiseError as e:
        sys.exit("plot_flight: %s" % e)
    out = args.out or os.path.join(here, "..", "..", "build", "plots", sc.name)
    os.makedirs(out, exist_ok=True)
    summary, h = sc.run()
    t = h["time"]
    d = lambda xs: [math.degrees(x) for x in xs]  # noqa: E731
    written = []

    def save(fig, name):
        path = os.path.join(out, name + ".png")
        if os.path.exists(path) and not args.force:
            print("plot_flight: %s exists; kept (--force replaces it)" % path)
            plt.close(fig)
            return
        fig.tight_layout()
        fig.savefig(path, dpi=90)
        plt.close(fig)
        written.append(path)

    fig, ax = figure(4, "%s: controls" % sc.name)
    for a, key, unit in zip(ax, ("elevator", "aileron", "rudder", "power"), ("deg", "deg", "deg", "")):
        a.plot(t, d(h[key]) if unit else h[key])
        a.set_ylabel("%s %s" % (key, unit))
    ax[-1].set_xlabel("time (s)")
    save(fig, "controls")

    fig, ax = figure(2, "%s: velocity" % sc.name)
    ax[0].plot(t, h["V"]); ax[0].set_ylabel("V (m/s)")
    ax[1].plot(t, h["Cv"]); ax[1].set_ylabel("Cv")
    ax[-1].set_xlabel("time (s)")
    save(fig, "velocity")

    fig, ax = figure(2, "%s: height and distance" % sc.name)
    ax[0].plot(t, h["H"]); ax[0].set_ylabel("H (m)")
    ax[1].plot(t, h["x"]); ax[1].set_ylabel("distance (m)")
    ax[-1].set_xlabel("time (s)")
    save(fig, "height")

    fig, ax = figure(3, "%s: angles" % sc.name)
    ax[0].plot(t, d(h["alpha"])); ax[0].set_ylabel("alpha (deg)")
    ax[1].plot(t, d(h["gamma"])); ax[1].set_ylabel("gamma (deg)")
    ax[2].plot(t, d(h["theta"])); ax[2].set_ylabel("theta (deg)")
    ax[-1].set_xlabel("time (s)")
    save(fig, "angles")

    for slot in ("aero", "hydro"):
        fig, ax = figure(2, "%s: %s forces and moments (body axes)" % (sc.name, slot))
        for c in ("Fx", "Fy", "Fz"):
            ax[0].plot(t, h["%s_%s" % (slot, c)], label=c)
        for c in ("Mx", "My", "Mz"):
            ax[1].plot(t, h["%s_%s" % (slot, c)], label=c)
        ax[0].set_ylabel("force (N)"); ax[0].legend(loc="best")
        ax[1].set_ylabel("moment (N m)"); ax[1].legend(loc="best")
        ax[-1].set_xlabel("time (s)")
        save(fig, slot)

    fig, ax = figure(1, "%s: forces along body x (thesis Figure 4.10)" % sc.name)
    ax[0].plot(t, h["prop_Fx"], label="thrust")
    ax[0].plot(t, [-(a + w) for a, w in zip(h["aero_Fx"], h["hydro_Fx"])], label="-(aero + hydro)")
    ax[0].plot(t, h["gravity_Fx"], label="gravity")
    ax[0].set_ylabel("force (N)"); ax[0].set_xlabel("time (s)"); ax[0].legend(loc="best")
    save(fig, "x_balance")

    if max(abs(y) for y in h["y"]) > 1.0:
        fig, a = plt.subplots(figsize=(6, 6))
        a.plot(h["y"], h["x"])
        a.set_xlabel("east (m)"); a.set_ylabel("north (m)"); a.set_aspect("equal")
        a.set_title("%s: ground track" % sc.name)
        save(fig, "track")

    for label, (value, unit) in summary.items():
        print("%s: %s %s" % (label, "not reached" if value != value else "%.4g" % value, unit))
    for p in written:
        print("wrote", os.path.relpath(p))


if __name__ == "__main__":
    main()
