#!/usr/bin/env python3
"""Per sweep of a grainsweep cache: how well the bottom wall held the confining stress.

Reads every sweep entry's step table and series (HDF5, h5py) and prints one CSV row per sweep:
the least and greatest drive-period mean of the bottom-wall stress over each step's averaging
window (its last N' periods), the least and greatest step mean, the number of steps whose mean
is further than the tolerance from sigma, and the bottom wall's travel over the whole sweep.
Works on caches of any version of the sweep stage (it recomputes from the stored series rather
than reading the step records' own confinement fields).

usage: sweep_confinement.py CACHE [--tolerance 0.02] > table.csv
"""
import argparse
import csv
import glob
import json
import os
import sys

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cache")
    ap.add_argument("--tolerance", type=float, default=0.02)
    a = ap.parse_args()
    out = csv.writer(sys.stdout)
    out.writerow(["sweep", "stress_Pa", "amplitude_m", "period_mean_min_Pa", "period_mean_max_Pa",
                  "step_mean_min_Pa", "step_mean_max_Pa", "steps_outside_tolerance", "steps",
                  "bottom_travel_m"])
    rows = []
    for manifest in glob.glob(os.path.join(a.cache, "entries", "*", "*", "manifest.json")):
        m = json.load(open(manifest))
        if m["kind"] != "sweep":
            continue
        p = m["params"].get("step", m["params"])
        with h5py.File(os.path.join(os.path.dirname(manifest), "data.h5"), "r") as f:
            steps, series = f["tables/steps"], f["tables/series"]
            spp = steps["samples_per_period"][:].astype(int)
            first = steps["first_row"][:].astype(int)
            count = steps["rows"][:].astype(int)
            averaged = steps["averaging_periods"][:].astype(int)
            stress, y = series["bottom_stress"][:], series["bottom_y"][:]
        sigma = p["stress"]
        period_means, step_means = [], []
        for k in range(len(first)):
            s = stress[first[k]:first[k] + count[k]][-averaged[k] * spp[k]:]
            whole = (len(s) // spp[k]) * spp[k]
            period_means.extend(s[:whole].reshape(-1, spp[k]).mean(axis=1))
            step_means.append(s.mean())
        step_means = np.array(step_means)
        outside = int(np.sum(np.abs(step_means / sigma - 1) > a.tolerance))
        rows.append([m["label"], sigma, p["amplitude"], min(period_means), max(period_means),
                     step_means.min(), step_means.max(), outside, len(first), y[-1] - y[0]])
    for r in sorted(rows, key=lambda r: (r[1], r[2], r[0])):
        out.writerow([r[0], "%.6g" % r[1], "%.3g" % r[2]] + ["%.5g" % x for x in r[3:7]] +
                     [r[7], r[8], "%.3g" % r[9]])


if __name__ == "__main__":
    main()
