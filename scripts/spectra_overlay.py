#!/usr/bin/env python3
"""The epsilon_local(omega) curves of several sweeps over one another, one panel per stress.

usage: scripts/spectra_overlay.py [--from OMEGA] [--to OMEGA] EXPORT OUT_STEM [SWEEP ...]

EXPORT is a `grainsweep export` folder; its steps.csv holds every frequency step of every sweep
(omega_rad_s, local_strain, stress_Pa, sweep); --from and --to keep only the steps in that band
of omega [rad/s] (a window around one resonance of a longer sweep). Draws the named sweeps (all
of them when none is named), one panel per stress, each curve's highest point marked, to
OUT_STEM.png and OUT_STEM.svg. Writes OUT_STEM.csv too: per sweep and stress, the highest grid
point (omega, epsilon_local) and the onset there as `grainsweep bench accuracy` defines it
(analysis/onset.hpp, ONSET_FRACTION 0.8), for exports whose cache is gone. Used for the softened
regime's floor in docs/accuracy.md, where the reference, the same plan on a grid shifted by half
a step, the plan at half the drive per step and the error-controlled plan are drawn together.
"""

import csv
import sys
from collections import defaultdict

ONSET_FRACTION = 0.8


def onset(points, fraction):
    """analysis::resonance_onset from the window's start to its highest point: from the lowest
    point before the top, going up, the first omega at which epsilon_local reaches fraction x the
    top (linear between grid points)."""
    top = max(range(len(points)), key=lambda k: points[k][1])
    low = min(range(top + 1), key=lambda k: points[k][1])
    level = fraction * points[top][1]
    if points[low][1] >= level:
        return points[low][0]
    for (o0, e0), (o1, e1) in zip(points[low:top], points[low + 1 : top + 1]):
        if e0 < level <= e1:
            return o0 + (level - e0) / (e1 - e0) * (o1 - o0)
    return points[top][0]


def write_summary(curves, path):
    with open(path, "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["sweep", "stress_Pa", "steps", "omega_at_max_rad_s", "local_strain_max",
                      "onset_fraction", "onset_omega_rad_s"])
        for (stress, sweep), points in sorted(curves.items()):
            points.sort()
            top = max(points, key=lambda p: p[1])
            out.writerow([sweep, f"{stress:g}", len(points), f"{top[0]:.6g}", f"{top[1]:.6g}",
                          ONSET_FRACTION, f"{onset(points, ONSET_FRACTION):.6g}"])


def main(argv):
    args = argv[1:]
    band = [float("-inf"), float("inf")]
    while args and args[0] in ("--from", "--to"):
        if len(args) < 2:
            sys.exit(__doc__)
        band[args[0] == "--to"] = float(args[1])
        args = args[2:]
    if len(args) < 2:
        sys.exit(__doc__)
    export, stem, wanted = args[0], args[1], set(args[2:])
    curves = defaultdict(list)  # (stress, sweep) -> [(omega, strain)]
    with open(f"{export}/steps.csv", newline="") as f:
        for row in csv.DictReader(f):
            if wanted and row["sweep"] not in wanted:
                continue
            if not band[0] <= float(row["omega_rad_s"]) <= band[1]:
                continue
            key = (float(row["stress_Pa"]), row["sweep"])
            curves[key].append((float(row["omega_rad_s"]), float(row["local_strain"])))
    if not curves:
        sys.exit(f"no steps of the named sweeps in {export}/steps.csv")
    write_summary(curves, f"{stem}.csv")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("matplotlib is needed (Debian: python3-matplotlib)")
    stresses = sorted({s for s, _ in curves})
    fig, axes = plt.subplots(1, len(stresses), figsize=(6.5 * len(stresses), 4.5), squeeze=False)
    for ax, stress in zip(axes[0], stresses):
        for (s, sweep), points in sorted(curves.items()):
            if s != stress:
                continue
            points.sort()
            omega = [p[0] for p in points]
            strain = [p[1] for p in points]
            (line,) = ax.plot(omega, strain, marker=".", markersize=3, linewidth=0.8, label=sweep)
            top = max(range(len(strain)), key=strain.__getitem__)
            ax.plot(omega[top], strain[top], marker="*", markersize=12, color=line.get_color())
        ax.set_title(f"sigma = {stress / 1e3:g} kPa")
        ax.set_xlabel("omega [rad/s]")
        ax.set_ylabel("epsilon_local")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(f"{stem}.{ext}", dpi=120)
    print(f"wrote {stem}.csv, {stem}.png and {stem}.svg")


if __name__ == "__main__":
    main(sys.argv)
