"""Error against cost of each sweep variant (grainsweep bench accuracy).

Reads accuracy.csv (one row per variant, reference and mode) and draws, log-log, the relative
error of the resonance frequency and of the peak strain against the variant's work, its DEM
steps as a fraction of its reference's (a larger time step saves steps, not simulated time).
Writes accuracy.png and accuracy.svg beside the table.
"""

import argparse
import csv
import math
import os


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--table", required=True, help="accuracy.csv")
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    with open(args.table, newline="") as f:
        rows = list(csv.DictReader(f))
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), constrained_layout=True)
    markers = ["o", "s", "^", "D", "v", "P", "X", "*"]
    variants = sorted({r["variant"] for r in rows})
    floor = 1e-5  # errors below it are drawn on it, so exact agreement stays visible
    for ax, column, label in (
        (axes[0], "omega_error", r"$|\omega - \omega_{ref}| / \omega_{ref}$"),
        (axes[1], "local_strain_error", r"$|\epsilon - \epsilon_{ref}| / \epsilon_{ref}$ at the peak"),
    ):
        for i, v in enumerate(variants):
            for mode in (0, 1):
                pts = [
                    (1.0 / float(r["dem_step_ratio"]), max(floor, abs(float(r[column]))))
                    for r in rows
                    if r["variant"] == v and int(float(r["mode"])) == mode
                    and math.isfinite(float(r[column]))
                ]
                if not pts:
                    continue
                ax.scatter(
                    [p[0] for p in pts],
                    [p[1] for p in pts],
                    marker=markers[i % len(markers)],
                    facecolors="none" if mode else None,
                    edgecolors=f"C{i}",
                    color=f"C{i}",
                    label=f"{v}, mode {mode + 1}",
                )
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("DEM steps / reference's")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].axhline(0.01, color="k", lw=0.8, ls="--")
    axes[1].axhline(0.03, color="k", lw=0.8, ls="--")
    axes[0].legend(fontsize=7)
    axes[0].set_title("resonance frequency (target 1 %)")
    axes[1].set_title("peak local strain (target 3 %)")
    stem = os.path.splitext(args.table)[0]
    fig.savefig(stem + ".png", dpi=150)
    fig.savefig(stem + ".svg")


if __name__ == "__main__":
    main()
