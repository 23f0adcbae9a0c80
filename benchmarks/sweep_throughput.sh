#!/usr/bin/env bash
# The sweep's stepping speed against `bench run` on the same packing and binary (issue: sampling
# inside the run): rounds alternate the two, at 1 and 2 threads, so that a noisy machine affects
# both alike. The sweep is `protocol sweep` of data/bench/packed_4100.json (its beads sorted by
# cell as the scene enters, as bench run sorts them) at the paper's 50
# samples per period and N = 100, N' = 60, omega 1e5 ... 2e5 rad/s; its rate is beads x DEM steps / the sweep node's
# wall time (stepping, sampling, step records and checkpoints included). The bench runs 1e5
# steps, a wall time of the order of the sweep's, so that both see the same clock behaviour.
# Usage: benchmarks/sweep_throughput.sh [ROUNDS] [BUILD_DIR]
set -euo pipefail
rounds=${1:-3}
build=${2:-build}
gs="$build/src/cli/grainsweep"
scene=data/bench/packed_4100.json
beads=$(python3 -c "import json; print(len(json.load(open('$scene'))['particles']))")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf "round threads bench_p_steps_s sweep_p_steps_s ratio\n"
for round in $(seq 1 "$rounds"); do
  for threads in 1 2; do
    bench=$("$gs" bench run -j "$threads" --steps 100000 --scene "$scene" | sed -n 's/^particle_steps_per_s=//p')
    cp "$scene" "$work/sample.json"
    "$gs" protocol sweep "$work/sample.json" --stress 7e5 --amplitude 2e-8 --from 1e5 --to 2e5 \
      --count 3 --periods 100 --averaging 60 --samples 50 -j "$threads" \
      --cache "$work/cache-$round-$threads" --workflow-out "$work/w.json" > "$work/log" 2>&1
    # The run summary's sweep row: outcome, wall (s), DEM steps, node.
    read -r wall steps < <(awk '$1 == "ran" && $4 ~ /^sweep\// {sub(/s$/, "", $2); gsub(/,/, "", $3); print $2, $3}' "$work/log")
    python3 - "$round" "$threads" "$bench" "$beads" "$steps" "$wall" <<'PY'
import sys
r, t, bench, beads, steps, wall = sys.argv[1:]
sweep = float(beads) * float(steps) / float(wall)
print(f"{r} {t} {float(bench):.4g} {sweep:.4g} {sweep / float(bench):.3f}")
PY
  done
done
