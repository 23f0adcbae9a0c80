#!/usr/bin/env python3
"""Per sweep of a `grainsweep export`: the resonances its peak search found and the strain
profile at each, against the lambda/4, 3 lambda/4 and lambda/2 shapes.

For each resonance it prints omega, the ratio to the sweep's first resonance, the strain
amplitude between adjacent slabs from bottom (h = 0) to top (h = 1, the driven wall) relative
to its largest value, and the shape the profile is closest to (least squares against the
normalised ideal profiles the export carries, and those quarter-wave profiles mirrored, with
the free end at the bottom wall). Plain CSV, standard library only.

usage: mode_shape_summary.py EXPORT_DIR
"""
import csv
import math
import sys
from collections import defaultdict


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    rows = list(csv.DictReader(open(sys.argv[1] + "/mode_shapes_strain_profile.csv")))
    groups = defaultdict(list)
    for r in rows:
        key = (r["sweep"], float(r["stress_Pa"]), float(r["amplitude_m"]), r["friction"])
        groups[key].append(r)
    print("sweep | stress_kPa | resonance | omega_rad_s | omega/omega_1 | strain bottom -> top "
          "(relative to its largest) | closest ideal shape (rms misfit)")
    for key in sorted(groups, key=lambda k: (k[1], k[0], k[2])):
        by_res = defaultdict(list)
        for r in groups[key]:
            by_res[int(r["resonance"])].append(r)
        first = None
        for res in sorted(by_res):
            prof = sorted(by_res[res], key=lambda r: float(r["relative_height"]))
            omega = float(prof[0]["omega_rad_s"])
            first = first or omega
            a = [float(r["strain_amplitude"]) for r in prof]
            top = max(a) or 1.0
            misfit = {}
            ideals = {s: [float(r[s]) for r in prof]
                      for s in ("lambda_quarter", "three_quarter_lambda", "lambda_half")}
            # The export's quarter-wave shapes have their free end (no strain) at the top wall,
            # as the paper describes; the same shapes with the free end at the bottom wall:
            for s in ("lambda_quarter", "three_quarter_lambda"):
                ideals[s + "_free_bottom"] = ideals[s][::-1]
            for shape, ideal in ideals.items():
                norm = max(ideal) or 1.0
                misfit[shape] = math.sqrt(
                    sum((x / top - i / norm) ** 2 for x, i in zip(a, ideal)) / len(a))
            best = min(misfit, key=misfit.get)
            profile = " ".join("%.2f" % (x / top) for x in a)
            print(f"{key[0]} | {key[1] / 1e3:.0f} | {res} | {omega:.4g} | {omega / first:.2f} | "
                  f"{profile} | {best} ({misfit[best]:.2f})")


if __name__ == "__main__":
    main()
