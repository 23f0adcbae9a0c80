#include "pipeline/exec/slurm_job_script.hpp"

namespace gs::pipeline {

std::string node_job_script() {
  return R"SCRIPT(#!/bin/bash
# One node of a grainsweep campaign as a Slurm job (written by `grainsweep run --executor slurm`;
# see docs/cluster.md). usage: node-job.sh GRAINSWEEP WORKFLOW KEY CACHE THREADS
set -u
bin=$1 workflow=$2 key=$3 cache=$4 threads=$5
job=${SLURM_JOB_ID:-0}
restart=${SLURM_RESTART_COUNT:-0}
warned=0
node=
trap 'warned=1; [ -n "$node" ] && kill -USR1 "$node" 2>/dev/null' USR1
trap '[ -n "$node" ] && kill -TERM "$node" 2>/dev/null' TERM
trap '[ -n "$node" ] && kill -INT "$node" 2>/dev/null' INT

record() {  # record EXIT REQUEUED
  local dir=$cache/slurm/exits tmp
  mkdir -p "$dir"
  tmp=$dir/.$job.$$.tmp
  printf '{"job": "%s", "key": "%s", "exit": %d, "start": %s, "end": %s, "host": "%s", "restart": %d, "requeued": %s}\n' \
    "$job" "$key" "$1" "$start" "$(date +%s.%3N)" "$(hostname)" "$restart" "$2" >"$tmp" &&
    cp -f "$tmp" "$dir/.$job.r$restart.$$.tmp" && mv -f "$dir/.$job.r$restart.$$.tmp" "$dir/$job.r$restart.json" &&
    mv -f "$tmp" "$dir/$job.json"
}

start=$(date +%s.%3N)
echo "grainsweep job $job (restart $restart) on $(hostname) at $(date -u +%FT%TZ)" >&2
# The node runs under a subshell that ignores the signals and only waits, so that its wait is
# never interrupted and returns the node's own exit status (bash's wait, interrupted by a trap,
# can lose it). The node sets its own handlers; this script forwards what Slurm sends it alone.
status_file=$cache/slurm/exits/.$job.$$.status
mkdir -p "$cache/slurm/exits"
rm -f "$status_file" "$status_file.pid"
(
  trap '' TERM INT USR1
  "$bin" node "$workflow" "$key" --cache "$cache" --threads "$threads" &
  echo $! >"$status_file.pid"
  wait $!
  echo $? >"$status_file"
) &
runner=$!
while [ -z "$node" ] && kill -0 "$runner" 2>/dev/null; do
  node=$(cat "$status_file.pid" 2>/dev/null || true)
  [ -n "$node" ] || sleep 0.05
done
# A trapped signal interrupts this wait; the node goes on to its checkpoint, so wait again.
while kill -0 "$runner" 2>/dev/null; do wait "$runner"; done
node=
rc=$(cat "$status_file" 2>/dev/null || echo 137)
rm -f "$status_file" "$status_file.pid"
if [ "$rc" -eq 130 ] && [ "$warned" -eq 1 ] && [ "$job" != 0 ]; then
  record "$rc" true
  echo "grainsweep job $job: stopped at a checkpoint before its time limit; requeued" >&2
  # The requeue ends this script with SIGTERM (the job keeps its id); if it fails, the
  # coordinator resubmits.
  trap 'exit 0' TERM
  if scontrol requeue "$job"; then sleep 300; fi
  record "$rc" false
  exit "$rc"
fi
record "$rc" false
exit "$rc"
)SCRIPT";
}

}  // namespace gs::pipeline
