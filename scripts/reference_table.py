#!/usr/bin/env python3
"""The reference's results, one row per sweep and resonance, from a `grainsweep export` folder.

usage: scripts/reference_table.py EXPORT_DIR OUT.csv

For every peak of every sweep in EXPORT_DIR/peaks.csv: the sweep's stress, amplitude and mean
drive strain; the peak frequency and its 1 sigma (cubic fit), epsilon_local at the peak and its 1 sigma, Q; and
<Z_c>, <SCR> and the bottom-wall confinement at the frequency step nearest the peak (from the
sweep's spectrum table); plus the sweep's frequency steps, DEM steps and simulated time (from
summary.json's per-sweep cost; for a sweep stored before sweeps recorded it, the spectrum's
dem_steps at the reference's dt of 8e-8 s).
"""

import csv
import glob
import json
import os
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__.split("\n\n")[1])
    export, out = sys.argv[1], sys.argv[2]
    with open(os.path.join(export, "summary.json")) as f:
        summary = json.load(f)
    dt = 8e-8  # the reference's time step, for sweeps stored without their cost
    spectra = {}
    for path in glob.glob(os.path.join(export, "spectra", "*.csv")):
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        if rows:
            key = (rows[0]["sweep"], float(rows[0]["stress_Pa"]), float(rows[0]["amplitude_m"]))
            spectra[key] = rows
    with open(os.path.join(export, "peaks.csv"), newline="") as f:
        peaks = list(csv.DictReader(f))
    header = [
        "sweep", "stress_Pa", "amplitude_m", "drive_strain", "mode", "omega_rad_s",
        "omega_uncertainty_rad_s", "local_strain_at_peak", "local_strain_uncertainty", "q_factor", "coordination_at_peak",
        "slipping_ratio_at_peak", "confined_at_peak", "frequency_steps", "dem_steps",
        "simulated_time_s",
    ]
    with open(out, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for p in peaks:
            key = (p["sweep"], float(p["stress_Pa"]), float(p["amplitude_m"]))
            rows = spectra.get(key, [])
            omega = float(p["omega_rad_s"])
            near = min(rows, key=lambda r: abs(float(r["omega_rad_s"]) - omega)) if rows else {}
            cost = None
            for label, entry in summary.get("sweeps", {}).items():
                parts = label.split("/")
                if len(parts) > 4 and parts[1] == p["sweep"] and "cost" in entry:
                    if parts[4] == f"A={float(p['amplitude_m']):g}":
                        cost = entry["cost"]
            if cost is not None:
                steps, dem, sim = cost["executed_steps"], cost["dem_steps"], cost["simulated_time"]
            else:
                steps = len(rows)
                dem = sum(int(float(r["dem_steps"])) for r in rows)
                sim = dem * dt
            w.writerow([
                p["sweep"], p["stress_Pa"], p["amplitude_m"], p["drive_strain"], p["peak"],
                p["omega_rad_s"], p["omega_uncertainty_rad_s"], p["height"],
                p.get("height_uncertainty", "nan"), p["q_factor"],
                near.get("coordination", "nan"), near.get("slipping_ratio", "nan"),
                near.get("confined", "nan"), steps, dem, repr(sim),
            ])


if __name__ == "__main__":
    main()
