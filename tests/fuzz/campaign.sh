#!/usr/bin/env bash
# A fuzzing campaign: every libFuzzer target in tests/fuzz (each fuzz_NAME.cpp, found by
# name, so targets added later join in) built as smoke.sh builds them, then run one after
# another for SECONDS in all (default 600), shared evenly, each over its seeds and
# dictionary and a working corpus kept between campaigns. Prints each target's execution
# count; exits non-zero when a target crashes, hangs or leaks, with the input left in
# $BUILD/fuzz-artifacts/ (make it a regression test).
#
#   tests/fuzz/campaign.sh [SECONDS]
#   FUZZ_BUILD_DIR  build directory (default build-fuzz)
#
# Seeds: tests/fuzz/corpus_NAME/ (fuzz_parse: tests/fuzz/corpus/); dictionary:
# tests/fuzz/NAME.dict (fuzz_parse: ctl.dict). Either may be missing.
set -euo pipefail
cd "$(dirname "$0")/../.."
SECONDS_ALL=${1:-600}
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
HERE=tests/fuzz

targets=()
for src in "$HERE"/fuzz_*.cpp; do
  targets+=("$(basename "$src" .cpp)")
done
[ ${#targets[@]} -gt 0 ] || { echo "campaign: no fuzz_*.cpp in $HERE" >&2; exit 1; }

if [ ! -f "$BUILD/build.ninja" ] || ! grep -q '^CTL_FUZZ:BOOL=ON$' "$BUILD/CMakeCache.txt"; then
  mkdir -p "$BUILD"
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$BUILD" -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCTL_FUZZ=ON >"$BUILD/configure.log" 2>&1 ||
    { cat "$BUILD/configure.log" >&2; echo "campaign: configure failed" >&2; exit 1; }
fi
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
for t in "${targets[@]}"; do
  name=${t#fuzz_}
  seeds="$HERE/corpus_$name"
  dict="$HERE/$name.dict"
  [ "$t" = fuzz_parse ] && seeds="$HERE/corpus" && dict="$HERE/ctl.dict"
  work="$BUILD/fuzz-campaign/$name"
  mkdir -p "$work"
  args=(-max_total_time="$each" -timeout=10 -rss_limit_mb=2048 -max_len=4096
        -artifact_prefix="$ARTIFACTS/$name-" -print_final_stats=1)
  [ -f "$dict" ] && args+=(-dict="$dict")
  dirs=("$work")
  [ -d "$seeds" ] && dirs+=("$seeds")
  log="$BUILD/fuzz-campaign/$name.log"
  if "$BUILD/tests/fuzz/$t" "${args[@]}" "${dirs[@]}" >"$log" 2>&1; then
    result=ok
  else
    result=FAILED
    status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -n 1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 | awk '{print $2}')
  total=$((total + ${execs:-0}))
  echo "campaign: $t $result: ${execs:-?} executions in $each s, coverage ${cov:-?}," \
    "corpus $(ls "$work" | wc -l)"
  if [ "$result" = FAILED ]; then
    tail -n 40 "$log" >&2
    grep -o 'Test unit written to .*' "$log" | tail -n 1 >&2 || true
  fi
done
echo "campaign: ${#targets[@]} targets, $total executions, $SECONDS_ALL s"
exit $status
