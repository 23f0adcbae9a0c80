#!/usr/bin/env bash
# How the stepper's speed grows with the thread count on a machine with more cores: grainsweep's
# bench at each count of THREADS in every round (and LIGGGHTS with as many MPI processes, where
# LIGGGHTS=1), the rounds alternating so that every count sees the same drift of the machine.
# Before the rounds, `grainsweep bench cores` times a cache line's round trip between every pair
# of CPUs (the cores the threads share their boundary beads across).
#
# The last line is machine-readable:
#   threads=T1,T2,... speed=S1,S2,... speedup=U1,U2,... efficiency=E1,E2,...
# (medians over the rounds, particle-steps/s; speedup over the first count, efficiency = speedup
# times the first count over the count).
#
# Builds nothing. Env (defaults):
#   GRAINSWEEP  path to the grainsweep binary (build/src/cli/grainsweep)
#   SCENE       scene (the 4100-bead packing tiled 4 x 4 by `bench tile`: 65,600 beads)
#   THREADS     counts to measure ("1 2 4 8 16", those above the CPU count left out)
#   STEPS       timed steps per run (1000)    WARMUP  untimed steps first (200)
#   ROUNDS      rounds, at least 3 (3)        SETTLE_S  pause before each run [s] (1)
#   LIGGGHTS    1: also LIGGGHTS, mpirun -np T (0)      MPIRUN_FLAGS  extra mpirun flags ("")
set -euo pipefail

STEPS=${STEPS:-1000}
source "$(dirname "$0")/common.sh"
rounds=${ROUNDS:-3}
[[ -x $gs ]] || die "grainsweep not found at $gs (build the grainsweep target, or set GRAINSWEEP)"
[[ $rounds -ge 3 ]] || die "ROUNDS=$rounds: at least 3 rounds are needed for a median"
with_lg=${LIGGGHTS:-0}
[[ $with_lg == 1 ]] && need_liggghts

cpus=$(nproc)
counts=()
for t in ${THREADS:-1 2 4 8 16}; do
  [[ $t =~ ^[1-9][0-9]*$ ]] || die "THREADS: '$t' is not a thread count (expected integers >= 1)"
  if [[ $t -le $cpus ]]; then counts+=("$t"); else echo "left out: $t threads on $cpus CPUs"; fi
done
[[ ${#counts[@]} -gt 0 ]] || die "THREADS: no count at or below the $cpus CPUs"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if [[ -z ${SCENE:-} ]]; then
  scene=$work/packed_65600.json
  "$gs" bench tile 4 --scene "$repo/data/bench/packed_4100.json" -o "$scene" > /dev/null
fi
[[ -f $scene ]] || die "scene $scene not found"
[[ $with_lg == 1 ]] && prepare_liggghts

echo "grainsweep thread curve: $(basename "$scene"), $steps timed steps after $warmup warm-up steps"
echo "machine: $cpus CPUs ($(lscpu | sed -n 's/^Model name: *//p')); $(uptime | sed 's/.*load/load/')"
if [[ $cpus -ge 2 ]]; then
  "$gs" bench cores --round-trips 20000 --repeats 3 > "$work/cores.out" ||
    die "grainsweep bench cores failed"
  echo "cache-line round trips between the CPUs: $(tail -1 "$work/cores.out")"
  echo "(every pair at the end)"
fi
echo
printf '%-6s %8s %16s %16s\n' round threads grainsweep LIGGGHTS
declare -A gs_runs lg_runs
for ((i = 1; i <= rounds; i++)); do
  for t in "${counts[@]}"; do
    a=$(run_gs "$t")
    gs_runs[$t]+="$a "
    b=-
    if [[ $with_lg == 1 ]]; then
      b=$(run_lg "$t")
      lg_runs[$t]+="$b "
    fi
    printf '%-6s %8s %16s %16s\n' "$i" "$t" "$a" "$b"
  done
done

echo
echo "medians over $rounds rounds (particle-steps/s):"
printf '%8s %14s %9s %11s %14s %9s %6s\n' threads grainsweep speedup efficiency LIGGGHTS speedup spread
base=$(median ${gs_runs[${counts[0]}]})
lg_base=
[[ $with_lg == 1 ]] && lg_base=$(median ${lg_runs[${counts[0]}]})
speeds=() speedups=() efficiencies=()
for t in "${counts[@]}"; do
  m=$(median ${gs_runs[$t]})
  u=$(awk -v m="$m" -v b="$base" 'BEGIN { printf "%.3f", m / b }')
  e=$(awk -v u="$u" -v t="$t" -v t0="${counts[0]}" 'BEGIN { printf "%.3f", u * t0 / t }')
  lm=- lu=-
  if [[ $with_lg == 1 ]]; then
    lm=$(median ${lg_runs[$t]})
    lu=$(awk -v m="$lm" -v b="$lg_base" 'BEGIN { printf "%.3f", m / b }')
  fi
  printf '%8s %14s %9s %11s %14s %9s %6s\n' "$t" "$m" "$u" "$e" "$lm" "$lu" "$(spread ${gs_runs[$t]})"
  speeds+=("$m") speedups+=("$u") efficiencies+=("$e")
done
[[ -f $work/cores.out ]] && { echo; sed 's/^/  /' "$work/cores.out"; }
echo "load at the end: $(uptime | sed 's/.*load/load/')"
join() { local IFS=,; echo "$*"; }
echo "threads=$(join "${counts[@]}") speed=$(join "${speeds[@]}") speedup=$(join "${speedups[@]}")" \
  "efficiency=$(join "${efficiencies[@]}")"
