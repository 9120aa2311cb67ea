#!/usr/bin/env bash
# `ctl farm` on a real Slurm (docs/farm.md): a single-node cluster on loopback
# (slurm_cluster.sh), a 24-frame render submitted as a job array of 4-frame chunks; every
# frame must exist, be byte-identical to a local `ctl render`, and `ctl farm status` must
# say 24 done. Then 4 frames are deleted, `ctl farm resubmit` submits them, and exactly 4
# frames are rendered again. Last, a frame that cannot be written fails its task, and
# status names it. Exit 77 (ctest: skipped) when Slurm or munge is missing.
#   farm_slurm_test.sh CTL SOURCE_DIR
set -euo pipefail
ctl=$(realpath "${1:?usage: farm_slurm_test.sh CTL SOURCE_DIR}")
src=$(realpath "${2:?usage: farm_slurm_test.sh CTL SOURCE_DIR}")
for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo; do
  if ! command -v "$tool" >/dev/null; then
    echo "farm test skipped: '$tool' is not installed (scripts/setup installs slurm-wlm and munge)"
    exit 77
  fi
done
if [ "$(id -u)" != 0 ]; then
  echo "farm test skipped: slurmd needs root"
  exit 77
fi

work=$(mktemp -d /tmp/ctl-farm-test.XXXXXX)
chmod 755 "$work"
cleanup() {
  "$src/tests/farm/slurm_cluster.sh" stop "$work/slurm" || true
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

fail() {
  echo "FAIL: $*"
  for log in "$work"/out/.ctl/logs/*.log "$work"/slurm/log/slurmctld.log; do
    [ -f "$log" ] && { echo "--- $log"; tail -n 20 "$log"; }
  done
  exit 1
}

# Until none of the jobs is in the queue; at most 4 minutes.
wait_for() {
  local ids=$1
  for _ in $(seq 1 1200); do
    [ -z "$(squeue -h -j "$ids" 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  fail "jobs $ids still queued after 4 minutes"
}

job_ids() {  # "ARRAY,REPORT" from submit's output
  sed -n 's/^ctl farm [a-z]*: job \([0-9]*\):.*/\1/p; s/^  then job \([0-9]*\) reports.*/\1/p' \
    <<<"$1" | paste -sd, -
}

"$src/tests/farm/slurm_cluster.sh" start "$work/slurm" || fail "the cluster did not start"
export SLURM_CONF="$work/slurm/slurm.conf"
cd "$work"
opts=(--frames 1-24 --width 48 --samples 1)
scene="$src/examples/procession.ctl"

out=$("$ctl" farm submit "$scene" "${opts[@]}" --chunk 4 -o out/f.####.png) || fail "submit: $out"
echo "$out"
ids=$(job_ids "$out")
[[ "$ids" =~ ^[0-9]+,[0-9]+$ ]] || fail "no job ids in: $out"
wait_for "$ids"

"$ctl" render "$scene" "${opts[@]}" -o local/f.####.png >/dev/null 2>&1 || fail "local render"
for f in $(seq -f '%04g' 1 24); do
  [ -f "out/f.$f.png" ] || fail "frame $f missing"
  cmp -s "out/f.$f.png" "local/f.$f.png" || fail "frame $f differs from the local render"
done
status=$("$ctl" farm status out)
echo "$status"
grep -q '24 frames: 24 done, 0 running, 0 queued, 0 failed, 0 missing' <<<"$status" ||
  fail "status does not say 24 done"
grep -q '"done": 24' out/.ctl/report.json || fail "the report job did not report 24 done"
[ "$(ls out/.ctl/reports | wc -l)" = 6 ] || fail "not 6 task reports: $(ls out/.ctl/reports)"

# A task's frames lost: only they are rendered again.
rm out/f.0005.png out/f.0006.png out/f.0007.png out/f.0008.png
status=$("$ctl" farm status out)
grep -q '24 frames: 20 done, 0 running, 0 queued, 0 failed, 4 missing' <<<"$status" ||
  fail "status after deleting 4 frames: $status"
out=$("$ctl" farm resubmit out) || fail "resubmit: $out"
echo "$out"
grep -q '4 of 24 frames to render again (4 missing, 0 stale or failed): 5-8' <<<"$out" ||
  fail "resubmit did not choose frames 5-8"
ids=$(job_ids "$out")
wait_for "$ids"
for f in $(seq -f '%04g' 1 24); do
  cmp -s "out/f.$f.png" "local/f.$f.png" || fail "frame $f differs after the resubmit"
done
grep -q '"rendered": 4,' out/.ctl/report.json || fail "the resubmit did not render exactly 4: $(cat out/.ctl/report.json)"
grep -q '"tasks": 1,' out/.ctl/report.json || fail "the resubmit was not 1 task"
# The manifest: the header, 24 lines, then only the 4 frames rendered again.
[ "$(wc -l < out/.ctl-manifest)" = 29 ] || fail "the manifest has $(wc -l < out/.ctl-manifest) lines, not 29"
"$ctl" farm status out | grep -q '24 frames: 24 done' || fail "status after the resubmit"

# A frame that cannot be written (a folder in its place) fails its task; status names the
# frame, the task and its log.
rm out/f.0013.png
mkdir out/f.0013.png
out=$("$ctl" farm resubmit out) || fail "resubmit: $out"
ids=$(job_ids "$out")
wait_for "$ids"
status=$("$ctl" farm status out)
echo "$status"
grep -q '24 frames: 23 done, 0 running, 0 queued, 1 failed, 0 missing' <<<"$status" ||
  fail "status does not show the failed frame"
array=${ids%%,*}
grep -qF "failed: frame 13, task ${array}_0: " <<<"$status" || fail "status does not name the task"
grep -qF "log: $work/out/.ctl/logs/${array}_0.log" <<<"$status" || fail "status does not give the log"
grep -q '"tasks_failed": 1,' out/.ctl/report.json || fail "the report does not count the failed task"
echo "farm test passed"
