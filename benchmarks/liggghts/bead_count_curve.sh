#!/usr/bin/env bash
# How the stepper's speed per bead changes with the bead count at a fixed sample height: the
# 4100-bead packing tiled in x and z (`grainsweep bench tile`), every size timed at every thread
# count in every round, the order of the sizes reversed every other round so that each size sees
# the same drift of the machine. First `grainsweep bench memory` times one core's streaming
# speed against the data's size; the force pass's data per step at each size (`bench run`'s
# "force pass data") says where on that curve the size falls.
#
# The last line is machine-readable, for the first thread count:
#   beads=B1,B2,... pass_mb=M1,M2,... speed=S1,S2,... per_bead=R1,R2,...
# (speed: the median over the rounds [particle-steps/s]; per_bead: that over the first size's).
#
# Builds nothing. Env (defaults):
#   GRAINSWEEP  path to the grainsweep binary (build/src/cli/grainsweep)
#   TILES       sizes as copies in x by copies in z ("1x1 2x2 3x2 3x3 4x3 4x4 5x4")
#   THREADS     thread counts ("1")
#   PARTICLE_STEPS  beads x timed steps per run (6e7; at least 200 steps)
#   WARMUP      untimed steps first (200)     ROUNDS  rounds, at least 3 (3)
#   SETTLE_S    pause before each run [s] (1)
set -euo pipefail

source "$(dirname "$0")/common.sh"
rounds=${ROUNDS:-3}
[[ -x $gs ]] || die "grainsweep not found at $gs (build the grainsweep target, or set GRAINSWEEP)"
[[ $rounds -ge 3 ]] || die "ROUNDS=$rounds: at least 3 rounds are needed for a median"
particle_steps=$(awk -v p="${PARTICLE_STEPS:-6e7}" 'BEGIN { printf "%.0f", p }')
[[ $particle_steps -gt 0 ]] || die "PARTICLE_STEPS=${PARTICLE_STEPS}: expected a positive number"
threads=(${THREADS:-1})
for t in "${threads[@]}"; do
  [[ $t =~ ^[1-9][0-9]*$ ]] || die "THREADS: '$t' is not a thread count (expected integers >= 1)"
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tiles=(${TILES:-1x1 2x2 3x2 3x3 4x3 4x4 5x4})
declare -A beads steps_of
for tile in "${tiles[@]}"; do
  [[ $tile =~ ^([1-9][0-9]*)x([1-9][0-9]*)$ ]] ||
    die "TILES: '$tile' is not a size (expected copies in x 'x' copies in z, e.g. 4x3)"
  "$gs" bench tile "${BASH_REMATCH[1]}" --copies-z "${BASH_REMATCH[2]}" \
    --scene "$repo/data/bench/packed_4100.json" -o "$work/tile_$tile.json" > "$work/tile.out" ||
    die "grainsweep bench tile $tile failed"
  beads[$tile]=$(sed -n 's/^wrote [^ ]*: \([0-9]*\) beads.*/\1/p' "$work/tile.out")
  s=$((particle_steps / beads[$tile]))
  steps_of[$tile]=$((s < 200 ? 200 : s))
done

echo "grainsweep per-bead speed against the bead count: tiles ${tiles[*]}, threads ${threads[*]}"
echo "machine: $(nproc) CPUs ($(lscpu | sed -n 's/^Model name: *//p')); $(uptime | sed 's/.*load/load/')"
"$gs" bench memory > "$work/memory.out" || die "grainsweep bench memory failed"
sed 's/^/  /' "$work/memory.out"
echo
printf '%-6s %6s %8s %8s %7s %10s %16s\n' round tile beads steps threads pass_MB grainsweep
declare -A runs pass_mb
for ((i = 1; i <= rounds; i++)); do
  order=("${tiles[@]}")
  if ((i % 2 == 0)); then
    order=()
    for ((k = ${#tiles[@]} - 1; k >= 0; k--)); do order+=("${tiles[k]}"); done
  fi
  for tile in "${order[@]}"; do
    scene=$work/tile_$tile.json
    steps=${steps_of[$tile]}
    for t in "${threads[@]}"; do
      a=$(run_gs "$t")
      runs[$tile,$t]+="$a "
      pass_mb[$tile,$t]=$(sed -n 's/^ *force pass data: \([0-9.]*\) MB.*/\1/p' "$work/gs_${t}_full.out")
      printf '%-6s %6s %8s %8s %7s %10s %16s\n' "$i" "$tile" "${beads[$tile]}" "$steps" "$t" \
        "${pass_mb[$tile,$t]}" "$a"
    done
  done
done

echo
echo "medians over $rounds rounds (particle-steps/s) and per bead against the first size:"
printf '%6s %8s %10s %7s %16s %9s %7s\n' tile beads pass_MB threads grainsweep per_bead spread
join() { local IFS=,; echo "$*"; }
for t in "${threads[@]}"; do
  first=$(median ${runs[${tiles[0]},$t]})
  b_list=() m_list=() s_list=() r_list=()
  for tile in "${tiles[@]}"; do
    m=$(median ${runs[$tile,$t]})
    r=$(awk -v m="$m" -v f="$first" 'BEGIN { printf "%.3f", m / f }')
    printf '%6s %8s %10s %7s %16s %9s %7s\n' "$tile" "${beads[$tile]}" "${pass_mb[$tile,$t]}" "$t" \
      "$m" "$r" "$(spread ${runs[$tile,$t]})"
    b_list+=("${beads[$tile]}") m_list+=("${pass_mb[$tile,$t]}") s_list+=("$m") r_list+=("$r")
  done
  if [[ $t == "${threads[0]}" ]]; then
    last="beads=$(join "${b_list[@]}") pass_mb=$(join "${m_list[@]}") speed=$(join "${s_list[@]}")"
    last+=" per_bead=$(join "${r_list[@]}")"
  fi
done
echo "load at the end: $(uptime | sed 's/.*load/load/')"
echo "$last"
