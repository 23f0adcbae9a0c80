#!/usr/bin/env python3
"""The measured cost of every DEM node a cache holds: label, kind, wall time and DEM steps from
the entries' manifests (docs/workflow-format.md, "The cache"), as CSV on stdout, with a last line
per kind summing them. A node resumed after a stop records the wall time of its last run only.

    scripts/node_costs.py CACHE_DIR [LABEL_PREFIX ...]
"""

import csv
import glob
import json
import os
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    prefixes = sys.argv[2:]
    rows = []
    for path in glob.glob(os.path.join(sys.argv[1], "entries", "*", "*", "manifest.json")):
        with open(path) as f:
            m = json.load(f)
        if not m.get("dem_steps"):
            continue
        if prefixes and not any(m["label"].startswith(p) for p in prefixes):
            continue
        rows.append(m)
    rows.sort(key=lambda m: m["label"])
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["label", "kind", "wall_s", "dem_steps", "resumed", "git_commit"])
    totals = {}
    for m in rows:
        out.writerow(
            [
                m["label"],
                m["kind"],
                "%.1f" % m["wall_seconds"],
                m["dem_steps"],
                int(bool(m.get("resumed"))),
                m.get("provenance", {}).get("git_commit", "")[:12],
            ]
        )
        t = totals.setdefault(m["kind"], [0, 0.0, 0])
        t[0] += 1
        t[1] += m["wall_seconds"]
        t[2] += m["dem_steps"]
    for kind, (n, wall, steps) in sorted(totals.items()):
        out.writerow(["total: %d %s nodes" % (n, kind), kind, "%.1f" % wall, steps, "", ""])


if __name__ == "__main__":
    main()
