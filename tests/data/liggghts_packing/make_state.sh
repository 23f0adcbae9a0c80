#!/usr/bin/env bash
# Remakes the committed LIGGGHTS test state of this folder (README.md) with the Debian
# `liggghts` (3.8.0): the loose start (make_loose.py), the LIGGGHTS run (in.make_state), and
# continuation.txt, the thermo rows of the state (first row) and of the continuation.
# Usage: tests/data/liggghts_packing/make_state.sh [OUT_DIR]   (default: this folder)
# Env: COMPACT, SETTLE, CONTINUE, EVERY override the steps of in.make_state.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$here}
mkdir -p "$out"
command -v liggghts > /dev/null || {
  echo "make_state.sh: liggghts not found (GRAINSWEEP_WITH_LIGGGHTS=1 scripts/install-deps.sh)" >&2
  exit 1
}
python3 "$here/make_loose.py" "$out"
(cd "$out" && liggghts -in "$here/in.make_state" -var data loose.data \
  -var compact "${COMPACT:-300000}" -var settle "${SETTLE:-40000}" \
  -var continue "${CONTINUE:-5000}" -var every "${EVERY:-100}" -log liggghts.log > /dev/null)
# Thermo rows after the line "Step KinEng top[11] ...": the run 0 of the state, then the
# continuation (its first row repeats the state's step).
python3 - "$out" << 'PY'
import sys
out = sys.argv[1]
blocks, rows = [], None
for line in open(f"{out}/liggghts.log"):
    f = line.split()
    if f and f[0] == "Step":
        rows = []
        blocks.append(rows)
    elif rows is not None and f and f[0].isdigit() and len(f) == 9:
        rows.append(f)
    elif line.startswith("Loop time"):
        rows = None
state, continuation = blocks[2], blocks[3]
with open(f"{out}/continuation.txt", "w") as t:
    t.write("# LIGGGHTS 3.8 thermo rows: the state (run 0), then the servo continuation\n")
    t.write("# step ke_J top_y_m top_fx_N top_fy_N top_fz_N bottom_fx_N bottom_fy_N bottom_fz_N\n")
    for r in state[:1] + continuation[1:]:
        t.write(" ".join(r) + "\n")
PY
rm -f "$out/loose.data" "$out/bottom.stl" "$out/top.stl"  # remade from make_loose.py
echo "make_state.sh: wrote the state and continuation.txt to $out"
