#!/usr/bin/env bash
# ctest `cluster.slurm_campaign` (label cluster): the campaign tests/cluster/campaign.json through
# a real one-machine Slurm (scripts/local-slurm.sh), started and stopped here.
#   1. `grainsweep run --executor slurm --time 1`: one job per DEM node, analysis in the
#      coordinator;
#   2. the 'cancel' sweep's job is scancel'ed after its first checkpoint: the coordinator
#      resubmits it and the new job resumes from the checkpoint;
#   3. the 'limit' sweep needs more than its one-minute limit: warned by Slurm (--signal), it
#      checkpoints and requeues itself, and completes across several runs of the job;
#   4. the export is compared byte for byte with a local run of the same workflow;
#   5. the coordinator run again submits nothing.
# Writes a transcript (jobs, cancellations, requeues, comparison, times) to OUTPUT/transcript.txt.
# usage: slurm_campaign.sh GRAINSWEEP SOURCE_DIR OUTPUT_DIR
set -euo pipefail
gs=$1 src=$2 out=$3
workflow=$src/tests/cluster/campaign.json
rm -rf "$out"
mkdir -p "$out"
transcript=$out/transcript.txt
say() { echo "$*" | tee -a "$transcript"; }
fail() {
  say "FAILED: $*"
  exit 1
}

# A runtime folder of its own (short: it holds munge's socket), ports picked free.
GRAINSWEEP_SLURM_DIR=$(mktemp -d /tmp/gs-slurm.XXXXXX)
export GRAINSWEEP_SLURM_DIR
coordinator=
cleanup() {
  [ -z "$coordinator" ] || kill "$coordinator" 2>/dev/null || true
  cp -r "$GRAINSWEEP_SLURM_DIR/log" "$out/slurm-logs" 2>/dev/null || true
  "$src/scripts/local-slurm.sh" stop >/dev/null 2>&1 || true
  rm -rf "$GRAINSWEEP_SLURM_DIR"
}
trap cleanup EXIT
"$src/scripts/local-slurm.sh" start | tee -a "$transcript"
export SLURM_CONF=$GRAINSWEEP_SLURM_DIR/etc/slurm.conf
sinfo | tee -a "$transcript"

label_cancel=sweep/cancel/s3/100kPa/A=2e-07/mu=0.22
label_limit=sweep/limit/s3/100kPa/A=2e-06/mu=0.22
cache=$out/cache-slurm
log=$out/coordinator.txt

say ""
say "== 1-3. grainsweep run --executor slurm --time 1 (coordinator output in $log)"
t0=$(date +%s.%N)
"$gs" run "$workflow" --cache "$cache" --executor slurm --time 1 --cpus-per-task 1 \
  --poll-interval 1 >"$log" 2>&1 &
coordinator=$!

# The 'cancel' sweep's job, once it has written a checkpoint.
job=
for _ in $(seq 600); do
  job=$(sed -n "s|^\[ckpt  \] $label_cancel: job \([0-9]*\): checkpoint after.*|\1|p" "$log" |
    head -1)
  [ -n "$job" ] && break
  kill -0 "$coordinator" 2>/dev/null || fail "the coordinator ended early: $(tail -20 "$log")"
  sleep 0.2
done
[ -n "$job" ] || fail "no checkpoint of $label_cancel within 120 s: $(tail -20 "$log")"
say "scancel $job   ($label_cancel, after its first checkpoint)"
scancel "$job"

rc=0
wait "$coordinator" || rc=$?
coordinator=
t1=$(date +%s.%N)
cat "$log" >>"$transcript"
[ "$rc" -eq 0 ] || fail "the coordinator exited with $rc"
grep -q "^\[stopped\] $label_cancel: job $job stopped (CANCELLED) at its checkpoint" "$log" ||
  fail "the cancelled job $job was not seen stopping at its checkpoint"
grep -q "^\[resub \] $label_cancel: job [0-9]* (resubmitted)" "$log" ||
  fail "the cancelled node was not resubmitted"
grep -q "^\[done  \] $label_cancel .*(resumed)" "$log" ||
  fail "the resubmitted job did not resume from the checkpoint"
grep -q "^\[requeue\] $label_limit: job [0-9]* stopped at its checkpoint before its time limit" \
  "$log" || fail "the 'limit' sweep was never requeued at its time limit"
grep -q "^\[done  \] $label_limit .*(resumed)" "$log" ||
  fail "the requeued job did not resume from the checkpoint"
# Every node ran here, none came from a cache.
nodes=$(sed -n 's/^nodes run: \([0-9]*\), reused from cache: 0, total: \1$/\1/p' "$log")
[ -n "$nodes" ] || fail "summary line"

say ""
say "== what Slurm saw (squeue -t all; scontrol show job for restarts; job-completion log)"
squeue -t all -o "%.6i %.22j %.10T %.10M %.10l %R" | tee -a "$transcript"
limit_job=$(sed -n "s|^\[requeue\] $label_limit: job \([0-9]*\) .*|\1|p" "$log" | head -1)
scontrol show job "$limit_job" | grep -E "JobId|JobState|Restarts|RunTime|TimeLimit" |
  tee -a "$transcript"
restarts=$(scontrol show job "$limit_job" | sed -n 's/.*Restarts=\([0-9]*\).*/\1/p')
[ "${restarts:-0}" -ge 1 ] || fail "job $limit_job shows Restarts=${restarts:-?}"
cat "$GRAINSWEEP_SLURM_DIR/log/jobcomp.log" >>"$transcript" 2>/dev/null || true
say "exit records of the jobs (one per run):"
for f in "$cache"/slurm/exits/*.r*.json; do cat "$f"; done | tee -a "$transcript"

say ""
say "== 4. the same workflow on this machine, and the exports compared byte for byte"
t2=$(date +%s.%N)
"$gs" run "$workflow" --cache "$out/cache-local" -j 2 >"$out/local.txt" 2>&1 ||
  fail "local run: $(tail -20 "$out/local.txt")"
t3=$(date +%s.%N)
sed -n '/^summary/,$p' "$out/local.txt" | tee -a "$transcript"
"$gs" export "$workflow" --cache "$cache" --to "$out/export-slurm" >/dev/null
"$gs" export "$workflow" --cache "$out/cache-local" --to "$out/export-local" >/dev/null
files=$(cd "$out/export-local" && find . -type f | wc -l)
if diff -r "$out/export-local" "$out/export-slurm" >"$out/diff.txt"; then
  say "diff -r export-local export-slurm: identical ($files files, snapshots included)"
else
  cat "$out/diff.txt" >>"$transcript"
  fail "the exports differ"
fi
awk -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" \
  'BEGIN { printf "wall time: Slurm campaign %.1f s (coordinator start to end), local run %.1f s\n", b - a, d - c }' |
  tee -a "$transcript"

say ""
say "== 5. the coordinator again: everything cached, nothing submitted"
"$gs" run "$workflow" --cache "$cache" --executor slurm --time 1 --poll-interval 1 \
  >"$out/again.txt" 2>&1 || fail "second coordinator: $(tail -20 "$out/again.txt")"
tail -1 "$out/again.txt" | tee -a "$transcript"
grep -q "^nodes run: 0, reused from cache: $nodes, total: $nodes$" "$out/again.txt" ||
  fail "the second coordinator did not find everything cached"
! grep -q "^\[submit\]" "$out/again.txt" || fail "the second coordinator submitted jobs"

"$src/scripts/local-slurm.sh" stop | tee -a "$transcript"
say "PASSED"
