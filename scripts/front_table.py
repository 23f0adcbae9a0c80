#!/usr/bin/env python3
"""The sample knobs of the run-time-against-error front: preparation and bead count.

usage: scripts/front_table.py OUT_DIR BASELINE=EXPORT [LABEL=EXPORT ...]

Each EXPORT is a `grainsweep export` folder of one workflow of workflows/front/ (a sample
prepared, cycled and swept over its first resonance at 55 and 695 kPa). For every label and
stress: the bead count, the packing fraction phi, the coordination Z, K and G from the
quasi-static cycles, omega_1 and its 1 sigma from the first peak of the sweep at that stress, and
what the preparation cost (DEM steps as recorded, bead-steps); then each quantity's relative
difference from BASELINE at the same stress. Writes OUT_DIR/front.csv and OUT_DIR/front.md, and,
with matplotlib, OUT_DIR/front.png and .svg (relative differences against the preparation's
bead-steps over the baseline's, one panel per quantity).
"""

import csv
import os
import sys


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def measure(export):
    """Rows keyed by stress: what one workflow's export says of its sample and first resonance."""
    out = {}
    for s in read_csv(os.path.join(export, "samples.csv")):
        stress = float(s["stress_Pa"])
        beads = int(float(s["small_beads"])) + int(float(s["large_beads"]))
        prep = float(s["preparation_dem_steps"])
        out[stress] = {
            "beads": beads,
            "phi": float(s["packing_fraction"]),
            "Z": float(s["coordination"]),
            "prep_dem_steps": prep,
            "prep_bead_steps": prep * beads,
            "K": float("nan"),
            "G": float("nan"),
            "omega1": float("nan"),
            "omega1_uncertainty": float("nan"),
        }
    for m in read_csv(os.path.join(export, "moduli_vs_stress.csv")):
        row = out.get(float(m["stress_Pa"]))
        if row is not None and m.get("bulk_Pa"):
            row["K"] = float(m["bulk_Pa"])
            row["G"] = float(m["shear_modulus_Pa"])
    for p in read_csv(os.path.join(export, "peaks.csv")):
        row = out.get(float(p["stress_Pa"]))
        if row is not None and int(float(p["peak"])) == 0:
            row["omega1"] = float(p["omega_rad_s"])
            row["omega1_uncertainty"] = float(p["omega_uncertainty_rad_s"])
    return out


QUANTITIES = ["phi", "Z", "K", "G", "omega1"]


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__.split("\n\n")[1])
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    runs = [a.split("=", 1) for a in sys.argv[2:]]
    measured = [(label, measure(export)) for label, export in runs]
    baseline = measured[0][1]
    header = ["label", "stress_Pa", "beads"] + QUANTITIES + [
        "omega1_uncertainty", "prep_dem_steps", "prep_bead_steps"
    ] + ["d_" + q for q in QUANTITIES] + ["prep_cost_ratio"]
    rows = []
    for label, by_stress in measured:
        for stress in sorted(by_stress):
            r = by_stress[stress]
            b = baseline.get(stress)
            row = {"label": label, "stress_Pa": stress, **r}
            for q in QUANTITIES:
                row["d_" + q] = (r[q] - b[q]) / b[q] if b else float("nan")
            row["prep_cost_ratio"] = r["prep_bead_steps"] / b["prep_bead_steps"] if b else float("nan")
            rows.append(row)
    with open(os.path.join(out_dir, "front.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=header)
        w.writeheader()
        for row in rows:
            w.writerow({k: row[k] for k in header})

    lines = [
        "| sample | sigma | beads | phi | Z | K [MPa] | G [MPa] | omega_1 [rad/s] | d phi | d Z "
        "| d K | d G | d omega_1 | preparation bead-steps (x baseline) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['label']} | {r['stress_Pa'] / 1e3:.0f} kPa | {r['beads']} | {r['phi']:.4f} "
            f"| {r['Z']:.3f} | {r['K'] / 1e6:.1f} | {r['G'] / 1e6:.1f} "
            f"| {r['omega1']:.0f} +- {r['omega1_uncertainty']:.0f} "
            + " ".join(f"| {100 * r['d_' + q]:+.2f} %" for q in QUANTITIES)
            + f" | {r['prep_bead_steps']:.3g} ({r['prep_cost_ratio']:.2f}) |"
        )
    with open(os.path.join(out_dir, "front.md"), "w") as f:
        f.write("\n".join(lines) + "\n")

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("front_table.py: matplotlib missing (python3-matplotlib): no figure", file=sys.stderr)
        return
    fig, axes = plt.subplots(1, len(QUANTITIES), figsize=(16, 3.6), constrained_layout=True)
    for ax, q in zip(axes, QUANTITIES):
        for i, stress in enumerate(sorted(baseline)):
            pts = [r for r in rows if r["stress_Pa"] == stress and r["label"] != measured[0][0]]
            ax.scatter([r["prep_cost_ratio"] for r in pts], [100 * r["d_" + q] for r in pts],
                       color=f"C{i}", label=f"{stress / 1e3:.0f} kPa")
            for r in pts:
                ax.annotate(r["label"], (r["prep_cost_ratio"], 100 * r["d_" + q]), fontsize=6)
        ax.axhline(0, color="k", lw=0.6)
        ax.set_xscale("log")
        ax.set_xlabel("preparation bead-steps / baseline's")
        ax.set_title(f"{q}: difference from baseline [%]")
    axes[0].legend()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, f"front.{ext}"), dpi=130)


if __name__ == "__main__":
    main()
