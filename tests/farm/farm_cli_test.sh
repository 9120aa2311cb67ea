#!/usr/bin/env bash
# `ctl farm` without a scheduler (docs/farm.md): --dry-run prints the job script and writes
# nothing; a folder with no farm record, a missing sbatch and bad options fail with their
# documented exit codes; `ctl farm script --parallel` prints a GNU parallel command line
# that, run here, renders the frames byte-identical to `ctl render` (when parallel is
# installed; said so when not).
#   farm_cli_test.sh CTL SOURCE_DIR
set -euo pipefail
ctl=$(realpath "${1:?usage: farm_cli_test.sh CTL SOURCE_DIR}")
src=$(realpath "${2:?usage: farm_cli_test.sh CTL SOURCE_DIR}")
work=$(mktemp -d /tmp/ctl-farm-cli.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
scene="$src/tests/render/roll.ctl"

# --dry-run: the script on stdout, nothing written.
script=$("$ctl" farm submit "$scene" --frames 1-10 --chunk 4 --width 32 --partition render \
  --time 00:30:00 --max-running 2 --dry-run -o out/f.####.png) || fail "dry run: $script"
for want in '#SBATCH --array=0-2%2' '#SBATCH --partition=render' '#SBATCH --time=00:30:00' \
  "#SBATCH --output=$work/out/.ctl/logs/%A_%a.log" '  1-4  # task 0' '  9-10  # task 2' \
  '--skip-existing --width 32' "-o '$work/out/f.####.png'"; do
  grep -qF -- "$want" <<<"$script" || fail "the dry run's script lacks '$want':
$script"
done
[ ! -e out ] || fail "--dry-run wrote $(ls -A out)"

# Exit codes: 3 no record, 2 bad options, 5 no scheduler.
set +e
msg=$("$ctl" farm status nowhere 2>&1); rc=$?
[ $rc = 3 ] && grep -q "no farm render in" <<<"$msg" || fail "status of nowhere: $rc $msg"
msg=$("$ctl" farm submit "$scene" --chunk 0 -o out/f.####.png 2>&1); rc=$?
[ $rc = 2 ] || fail "--chunk 0: $rc $msg"
msg=$("$ctl" farm submit "$scene" -o "my out/f.####.png" 2>&1); rc=$?
[ $rc = 2 ] && grep -q "may not hold spaces" <<<"$msg" || fail "a folder with a space: $rc $msg"
mkdir -p nobin
msg=$(PATH="$work/nobin" "$ctl" farm submit "$scene" -o out/f.####.png 2>&1); rc=$?
[ $rc = 5 ] && grep -q "is Slurm installed" <<<"$msg" || fail "no sbatch: $rc $msg"
set -e

# GNU parallel on this machine.
if ! command -v parallel >/dev/null; then
  echo "farm test of --parallel skipped: GNU parallel is not installed (scripts/setup installs it)"
  exit 0
fi
command=$("$ctl" farm script "$scene" --parallel --frames 1-10 --chunk 3 --width 32 \
  -o par/f.####.png) || fail "script --parallel: $command"
grep -q '::: 1-3 4-6 7-9 10$' <<<"$command" || fail "the chunks: $command"
bash -c "$command" </dev/null >parallel.out 2>&1 || fail "parallel: $(cat parallel.out)"
"$ctl" render "$scene" --frames 1-10 --width 32 -o local/f.####.png >/dev/null 2>&1
for f in $(seq -f '%04g' 1 10); do
  cmp -s "par/f.$f.png" "local/f.$f.png" || fail "frame $f from parallel differs"
done
[ "$(ls par/.ctl/reports | wc -l)" = 4 ] || fail "not 4 reports: $(ls par/.ctl/reports)"
[ -s par/.ctl/logs/parallel.joblog ] || fail "no job log"
echo "farm cli test passed"
