#!/usr/bin/env bash
# A fuzzing campaign: every libFuzzer target in tests/fuzz (each fuzz_NAME.cpp, found by
# name, so targets added later join in) built as smoke.sh builds them (the shared clang
# build, scripts/configure-sanitized), then run one after another for SECONDS in all
# (default 600), shared evenly, each over its seeds and dictionary and a working corpus
# kept between campaigns. Prints each target's execution count and CPU time; exits non-zero when a target crashes, hangs or leaks, with the input left in
# $BUILD/fuzz-artifacts/ (make it a regression test).
#
#   tests/fuzz/campaign.sh [--cpu] [SECONDS]
#   --cpu           SECONDS are CPU seconds, not wall-clock ones: each target runs until its
#                   process has used its share of CPU time (then it is interrupted and
#                   prints its final stats), so a loaded machine still gets the campaign
#                   asked for ("a 1-CPU-hour campaign": --cpu 3600)
#   FUZZ_BUILD_DIR  build directory (default build-sanitize, shared with scripts/sanitize)
#
# Seeds: tests/fuzz/corpus_NAME/ (fuzz_parse: tests/fuzz/corpus/); dictionary:
# tests/fuzz/NAME.dict (fuzz_parse: ctl.dict). Either may be missing.
set -euo pipefail
cd "$(dirname "$0")/../.."
CLOCK=wall
if [ "${1:-}" = --cpu ]; then
  CLOCK=cpu
  shift
fi
SECONDS_ALL=${1:-600}
BUILD=${FUZZ_BUILD_DIR:-build-sanitize}
HERE=tests/fuzz

targets=()
for src in "$HERE"/fuzz_*.cpp; do
  targets+=("$(basename "$src" .cpp)")
done
[ ${#targets[@]} -gt 0 ] || { echo "campaign: no fuzz_*.cpp in $HERE" >&2; exit 1; }

scripts/configure-sanitized "$BUILD"
cmake --build "$BUILD" -j2 --target "${targets[@]}" >"$BUILD/build-campaign.log" 2>&1 ||
  { tail -n 40 "$BUILD/build-campaign.log" >&2; echo "campaign: build failed" >&2; exit 1; }

each=$((SECONDS_ALL / ${#targets[@]}))
[ "$each" -ge 1 ] || each=1
ARTIFACTS="$BUILD/fuzz-artifacts"
mkdir -p "$ARTIFACTS"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
total=0
cpu_all=0
for t in "${targets[@]}"; do
  name=${t#fuzz_}
  seeds="$HERE/corpus_$name"
  dict="$HERE/$name.dict"
  [ "$t" = fuzz_parse ] && seeds="$HERE/corpus" && dict="$HERE/ctl.dict"
  work="$BUILD/fuzz-campaign/$name"
  mkdir -p "$work"
  args=(-timeout=10 -rss_limit_mb=2048 -max_len=4096
        -artifact_prefix="$ARTIFACTS/$name-" -print_final_stats=1)
  [ -f "$dict" ] && args+=(-dict="$dict")
  dirs=("$work")
  [ -d "$seeds" ] && dirs+=("$seeds")
  log="$BUILD/fuzz-campaign/$name.log"
  if [ "$CLOCK" = wall ]; then
    args+=(-max_total_time="$each")
  else
    args+=(-max_total_time=$((each * 100)))
  fi
  /usr/bin/time -f '%U %S' -o "$log.cpu" \
    "$BUILD/tests/fuzz/$t" "${args[@]}" "${dirs[@]}" >"$log" 2>&1 &
  pid=$!
  interrupted=0
  if [ "$CLOCK" = cpu ]; then
    # The fuzzer is the time process's one child; its CPU ticks are fields 14 and 15.
    tck=$(getconf CLK_TCK)
    while kill -0 "$pid" 2>/dev/null; do
      sleep 2
      child=$(pgrep -P "$pid" | head -n 1 || true)
      [ -n "$child" ] || continue
      used=$(awk -v tck="$tck" '{ printf "%d", ($14 + $15) / tck }' "/proc/$child/stat" \
             2>/dev/null || echo 0)
      if [ "$used" -ge "$each" ]; then
        interrupted=1
        kill -INT "$child" 2>/dev/null || true
        break
      fi
    done
  fi
  rc=0
  wait "$pid" || rc=$?
  # libFuzzer exits 72 (-interrupted_exitcode) when interrupted: the budget was spent.
  if [ "$rc" -eq 0 ] || { [ "$interrupted" = 1 ] && [ "$rc" -eq 72 ]; }; then
    result=ok
  else
    result=FAILED
    status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -n 1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 | awk '{print $2}')
  cpu=$(awk 'END { printf "%.0f", $1 + $2 }' "$log.cpu" 2>/dev/null || echo 0)
  total=$((total + ${execs:-0}))
  cpu_all=$((cpu_all + ${cpu:-0}))
  echo "campaign: $t $result: ${execs:-?} executions in $each $CLOCK s ($cpu CPU-s)," \
    "coverage ${cov:-?}, corpus $(ls "$work" | wc -l)"
  if [ "$result" = FAILED ]; then
    tail -n 40 "$log" >&2
    grep -o 'Test unit written to .*' "$log" | tail -n 1 >&2 || true
  fi
done
echo "campaign: ${#targets[@]} targets, $total executions, $SECONDS_ALL $CLOCK s, $cpu_all CPU-s"
exit $status
