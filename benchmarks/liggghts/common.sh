# Shared by the benchmark scripts of this folder (sourced, not run): the grainsweep binary, the
# scene and the step counts from the environment, the median of the arguments and their spread.
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
gs=${GRAINSWEEP:-$repo/build/src/cli/grainsweep}
scene=${SCENE:-$repo/data/bench/packed_4100.json}
steps=${STEPS:-3000}
warmup=${WARMUP:-200}

median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# max / min of the arguments (all positive).
spread() { printf '%s\n' "$@" | awk 'NR == 1 || $1 < lo { lo = $1 } NR == 1 || $1 > hi { hi = $1 } END { printf "%.3f\n", hi / lo }'; }
