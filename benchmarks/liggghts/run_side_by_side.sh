#!/usr/bin/env bash
# Side-by-side speed benchmark: grainsweep against LIGGGHTS 3.8 on the dense packed benchmark scene
# (data/bench/packed_4100.json: 4100 beads at 700 kPa, walls fixed), the same contact model in both
# (in.packed_bench; the differences are listed in README.md).
#
# Each round runs, one after the other, LIGGGHTS 1 process, grainsweep 1 thread, grainsweep
# 2 threads, LIGGGHTS 2 MPI processes (even rounds in the reverse order), so that the two runs of
# every ratio are next to each other in time: the two codes of a pair see the same machine
# load, and so do grainsweep's 1- and 2-thread runs. (A shared host's cores change speed for
# stretches of a fraction of a second to seconds; `bench run --pass-times` shows them.)
# Speed is particle-steps per second over the timed steps (after WARMUP untimed steps in both):
# grainsweep prints particle_steps_per_s; for LIGGGHTS it is N*M/X from its last
# "Loop time of X on P procs for N steps with M atoms" line. The last line of output is
#   ratio_1core=R1 ratio_2core=R2 speedup_2threads=S round_trip_ns=T1,T2,...
# (medians over the rounds; ratios are grainsweep over LIGGGHTS, S is grainsweep 2 over 1 thread;
# T per round, below).
#
# Builds nothing. Env (defaults):
#   GRAINSWEEP  path to the grainsweep binary (build/src/cli/grainsweep)
#   SCENE       benchmark scene (data/bench/packed_4100.json)
#   STEPS       timed steps per run (3000)     WARMUP  untimed steps first (200)
#   ROUNDS      rounds, at least 3 (3)         MPIRUN_FLAGS  extra mpirun flags ("")
#   SETTLE_S    pause before each run [s] (1)
#   SPREAD_LIMIT  largest max/min over the rounds of any series before a warning (1.15)
#   RT_LIMIT    cache-line round trip between CPUs 0 and 1 above which a round is flagged [ns]
#               (250)
# Before each round's 2-core runs, `grainsweep bench cores` times a cache line's round trip
# between CPUs 0 and 1 (column "rt ns"): the 2-thread stepper shares its boundary beads between
# the cores every step, and on a virtual machine that latency changes when the host moves the
# vCPUs, which no code on the guest controls.
# A wider sample for the cost's growth with the bead count: grainsweep bench tile 4 -o
# packed_65600.json writes the scene tiled 4 x 4 (65,600 beads); then SCENE=packed_65600.json.
set -euo pipefail

source "$(dirname "$0")/common.sh"
rounds=${ROUNDS:-3}

[[ -x $gs ]] || die "grainsweep not found at $gs (build the grainsweep target, or set GRAINSWEEP)"
[[ -f $scene ]] || die "scene $scene not found (grainsweep bench prepare writes it)"
need_liggghts
[[ $rounds -ge 3 ]] || die "ROUNDS=$rounds: at least 3 rounds are needed for a median"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prepare_liggghts

ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f\n", a / b }'; }

echo "grainsweep vs LIGGGHTS 3.8: $(basename "$scene"), $steps timed steps after $warmup warm-up steps"
echo "machine: $(nproc) cores; $(uptime | sed 's/.*load/load/')"
# Other work on the machine disturbs the timings (MPI's busy-waiting suffers most): say so.
awk -v l="$(cut -d' ' -f1 /proc/loadavg)" -v n="$(nproc)" 'BEGIN { if (l > 0.5 * n)
  printf "WARNING: 1-minute load %.2f on %d cores before the first run: timings are disturbed\n", l, n }'
echo "grainsweep: $gs"
echo "LIGGGHTS: $(command -v liggghts), serial for 1 core, mpirun -np 2 for 2 cores"
echo
printf '%-6s %5s %16s %16s %8s %8s\n' round cores grainsweep LIGGGHTS ratio "rt ns"
gs1=() lg1=() gs2=() lg2=() r1=() r2=() s2=() rts=() far=()
rt_limit=${RT_LIMIT:-250}
for ((i = 1; i <= rounds; i++)); do
  if ((i % 2)); then
    b=$(run_lg 1) a=$(run_gs 1 full) rt=$(round_trip) c=$(run_gs 2 full) d=$(run_lg 2)
  else
    rt=$(round_trip) d=$(run_lg 2) c=$(run_gs 2 full) a=$(run_gs 1 full) b=$(run_lg 1)
  fi
  gs1+=("$a") lg1+=("$b") r1+=("$(ratio "$a" "$b")")
  printf '%-6s %5s %16s %16s %8s\n' "$i" 1 "$a" "$b" "${r1[-1]}"
  gs2+=("$c") lg2+=("$d") r2+=("$(ratio "$c" "$d")") s2+=("$(ratio "$c" "$a")") rts+=("$rt")
  printf '%-6s %5s %16s %16s %8s %8s\n' "$i" 2 "$c" "$d" "${r2[-1]}" "$rt"
  [[ $rt != n/a ]] && awk -v r="$rt" -v l="$rt_limit" 'BEGIN { exit !(r > l) }' && far+=("$i")
done
echo
echo "medians over $rounds rounds (particle-steps/s):"
printf '  1 core : grainsweep %s  LIGGGHTS %s  ratio %s\n' "$(median "${gs1[@]}")" "$(median "${lg1[@]}")" "$(median "${r1[@]}")"
printf '  2 cores: grainsweep %s  LIGGGHTS %s  ratio %s\n' "$(median "${gs2[@]}")" "$(median "${lg2[@]}")" "$(median "${r2[@]}")"
printf '  grainsweep 2 threads / 1 thread: %s (per round: %s)\n' "$(median "${s2[@]}")" "${s2[*]}"
# A median hides a disturbed round, not a disturbed run: say when the rounds disagree.
limit=${SPREAD_LIMIT:-1.15}
for series in "grainsweep 1 thread:gs1" "LIGGGHTS 1 process:lg1" "grainsweep 2 threads:gs2" \
  "LIGGGHTS 2 processes:lg2" "grainsweep 2 / 1 threads:s2"; do
  name=${series%%:*}
  declare -n values=${series##*:}
  sp=$(spread "${values[@]}")
  awk -v s="$sp" -v l="$limit" 'BEGIN { exit !(s > l) }' &&
    printf 'WARNING: %s varies by a factor %s over the rounds (above SPREAD_LIMIT=%s): the machine was disturbed, rerun\n' "$name" "$sp" "$limit"
  unset -n values
done
[[ ${#far[@]} -gt 0 ]] &&
  printf 'WARNING: rounds %s ran with a cache-line round trip between CPUs 0 and 1 above RT_LIMIT=%s ns (%s): their 2-core figures measure the host'"'"'s placement of the vCPUs as much as the code\n' "${far[*]}" "$rt_limit" "${rts[*]}"
echo
echo "grainsweep skipping variants, 1 thread, once each (particle-steps/s):"
for v in no-rolling frictionless no-damping; do
  printf '  %-13s %s\n' "$v" "$(run_gs 1 "$v")"
done
echo
echo "grainsweep's own report of its last full-model runs (1 and 2 threads):"
sed 's/^/  /' "$work/gs_1_full.out" "$work/gs_2_full.out"
echo "load at the end: $(uptime | sed 's/.*load/load/')"
echo "ratio_1core=$(median "${r1[@]}") ratio_2core=$(median "${r2[@]}") speedup_2threads=$(median "${s2[@]}") round_trip_ns=$(IFS=,; echo "${rts[*]}")"
