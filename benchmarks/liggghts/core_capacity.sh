#!/usr/bin/env bash
# What two threads can gain on this machine, measured: the 2-thread speed-up of run_side_by_side.sh
# assumes two equal cores, and a shared VM's two vCPUs are not always equal. Each round runs the
# 1-thread bench pinned to CPU 0, then pinned to CPU 1, then both at once (two independent
# processes: the capacity of the two cores together, shared cache and memory included), then the
# 2-thread bench, and last `grainsweep bench cores` times a cache line's round trip between the
# two CPUs (what the 2-thread stepper pays each time a boundary bead's line changes core). The
# last line is machine-readable:
#   cpu0=A cpu1=B together=C two_threads=D efficiency=E round_trip_ns=F
# (medians, particle-steps/s; E = D / C, the share of the two cores' joint capacity that the
# 2-thread stepper gets; F in ns).
#
# Builds nothing. Env (defaults): GRAINSWEEP (build/src/cli/grainsweep), SCENE
# (data/bench/packed_4100.json), STEPS (3000), WARMUP (200), ROUNDS (5).
set -euo pipefail

source "$(dirname "$0")/common.sh"
rounds=${ROUNDS:-5}
[[ -x $gs ]] || die "grainsweep not found at $gs"
command -v taskset > /dev/null || die "taskset (util-linux) not found"
[[ $(nproc) -ge 2 ]] || die "needs 2 CPUs"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# $1 = threads, then an optional taskset CPU list; prints particle-steps/s.
bench() {
  local pin=()
  [[ -n ${2:-} ]] && pin=(taskset -c "$2")
  "${pin[@]}" "$gs" bench run --scene "$scene" --steps "$steps" --warmup "$warmup" --threads "$1" |
    sed -n 's/^particle_steps_per_s=//p'
}


echo "grainsweep 1-thread bench per CPU, both CPUs at once, and 2 threads ($steps steps)"
printf '%-6s %12s %12s %12s %12s %12s %12s %10s %8s\n' round cpu0 cpu1 "cpu0 (both)" "cpu1 (both)" \
  together "2 threads" efficiency "rt ns"
a=() b=() c=() d=() e=() f=()
for r in $(seq "$rounds"); do
  sleep 1
  x0=$(bench 1 0)
  sleep 1
  x1=$(bench 1 1)
  sleep 1
  bench 1 0 > "$work/both0" &
  y1=$(bench 1 1)
  wait
  y0=$(cat "$work/both0")
  sleep 1
  z=$(bench 2)
  sum=$(awk -v p="$y0" -v q="$y1" 'BEGIN { printf "%.4e", p + q }')
  eff=$(awk -v z="$z" -v s="$sum" 'BEGIN { printf "%.3f", z / s }')
  rt=$(round_trip 0 1)
  printf '%-6s %12s %12s %12s %12s %12s %12s %10s %8s\n' "$r" "$x0" "$x1" "$y0" "$y1" "$sum" "$z" \
    "$eff" "$rt"
  a+=("$x0") b+=("$x1") c+=("$sum") d+=("$z") e+=("$eff") f+=("$rt")
done
echo "cpu0=$(median "${a[@]}") cpu1=$(median "${b[@]}") together=$(median "${c[@]}")" \
  "two_threads=$(median "${d[@]}") efficiency=$(median "${e[@]}") round_trip_ns=$(median "${f[@]}")"
