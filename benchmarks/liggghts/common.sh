# Shared by the benchmark scripts of this folder (sourced, not run): the grainsweep binary, the
# scene and the step counts from the environment, the median of the arguments and their spread,
# and the timed runs of both codes (run_gs, run_lg: they write into $work, which the script
# makes).
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
gs=${GRAINSWEEP:-$repo/build/src/cli/grainsweep}
scene=${SCENE:-$repo/data/bench/packed_4100.json}
steps=${STEPS:-3000}
warmup=${WARMUP:-200}

median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# max / min of the arguments (all positive).
spread() { printf '%s\n' "$@" | awk 'NR == 1 || $1 < lo { lo = $1 } NR == 1 || $1 > hi { hi = $1 } END { printf "%.3f\n", hi / lo }'; }

die() {
  echo "$(basename "$0"): $*" >&2
  exit 1
}

need_liggghts() {
  local hint="GRAINSWEEP_WITH_LIGGGHTS=1 scripts/install-deps.sh installs LIGGGHTS and Open MPI"
  command -v liggghts > /dev/null || die "liggghts not found on PATH; $hint"
  command -v mpirun > /dev/null || die "mpirun not found on PATH; $hint"
}

# A short pause before each run lets the previous one's processes (mpirun's daemons) finish.
settle() { sleep "${SETTLE_S:-1}"; }

# grainsweep speed [particle-steps/s]; $1 = threads, $2 = variant (default full).
run_gs() {
  local out variant=${2:-full}
  settle
  out=$("$gs" bench run --scene "$scene" --steps "$steps" --warmup "$warmup" --threads "$1" \
    --variant "$variant") || die "grainsweep bench run failed (threads $1, variant $variant)"
  printf '%s\n' "$out" > "$work/gs_$1_$variant.out"  # the last run's details
  sed -n 's/^particle_steps_per_s=//p' <<< "$out" | tail -1
}

# The scene as a LIGGGHTS data file in $work, and what run_lg needs to read it.
prepare_liggghts() {
  lg_input=$repo/benchmarks/liggghts/in.packed_bench
  read -r -a mpirun_flags <<< "${MPIRUN_FLAGS:-}"
  "$gs" bench export-lammps --scene "$scene" --out "$work/packed.data" > /dev/null
  ly=$(awk '$3 == "ylo" { print $2 }' "$work/packed.data")
  [[ -n $ly ]] || die "could not read l_y from the exported data file"
  # --allow-run-as-root only where needed: Open MPI refuses root without it.
  root_flag=()
  [[ $(id -u) -eq 0 ]] && root_flag=(--allow-run-as-root)
  return 0
}

# LIGGGHTS speed [particle-steps/s]; $1 = MPI processes (1: serial, no mpirun).
run_lg() {
  local cmd=(liggghts -in "$lg_input" -var data packed.data -var steps "$steps" -var warmup "$warmup"
    -var ly "$ly" -log none)
  [[ $1 -gt 1 ]] && cmd=(mpirun "${root_flag[@]}" "${mpirun_flags[@]}" -np "$1" "${cmd[@]}")
  settle
  (cd "$work" && "${cmd[@]}" > "lg_$1.out" 2>&1) ||
    die "LIGGGHTS failed ($1 processes); its output: $(tail -5 "$work/lg_$1.out")"
  # Loop time of X on P procs for N steps with M atoms
  awk '/^Loop time of/ { x = $4; n = $9; m = $12 } END { if (x > 0) printf "%.4e\n", n * m / x }' \
    "$work/lg_$1.out"
}

# Cache-line round trip between CPUs $1 and $2 (default 0 and 1) [ns]; "n/a" where the binary has
# no bench cores.
round_trip() {
  local rt
  rt=$("$gs" bench cores --cpus "${1:-0},${2:-1}" --round-trips 20000 --repeats 3 2> /dev/null |
    sed -n 's/^round_trip_ns=\([0-9.]*\).*/\1/p')
  echo "${rt:-n/a}"
}
