#!/usr/bin/env bash
# Fuzz smoke: builds every libFuzzer target in tests/fuzz (each fuzz_NAME.cpp, found by
# name) in the shared clang build with ASan and UBSan (scripts/configure-sanitized), and
# runs each over its seed corpus plus a bounded, deterministic number of generated inputs.
# Exits non-zero on any crash, hang, leak or sanitizer report, leaving the input that
# caused it in $BUILD/fuzz-artifacts/. Idempotent; quick when already built.
#
#   FUZZ_BUILD_DIR  build directory (default build-sanitize, shared with scripts/sanitize)
#   FUZZ_RUNS       generated inputs to run per target (default 20000)
#
# Seeds: tests/fuzz/corpus_NAME/ (fuzz_parse: tests/fuzz/corpus/); dictionary:
# tests/fuzz/NAME.dict (fuzz_parse: ctl.dict), as campaign.sh.
set -euo pipefail
cd "$(dirname "$0")/../.."

BUILD=${FUZZ_BUILD_DIR:-build-sanitize}
RUNS=${FUZZ_RUNS:-20000}
HERE=tests/fuzz

targets=()
for src in "$HERE"/fuzz_*.cpp; do
  targets+=("$(basename "$src" .cpp)")
done
scripts/configure-sanitized "$BUILD"
if ! cmake --build "$BUILD" -j2 --target "${targets[@]}" >"$BUILD/build-fuzz.log" 2>&1; then
  tail -n 60 "$BUILD/build-fuzz.log" >&2
  echo "fuzz smoke: build failed" >&2
  exit 1
fi

# A fresh working corpus each time: every run starts from the seeds alone (-seed=1 fixes
# the mutations; the seed folders are read, never written).
WORK="$BUILD/fuzz-work"
ARTIFACTS="$BUILD/fuzz-artifacts"
rm -rf "$WORK"
mkdir -p "$WORK" "$ARTIFACTS"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
for target in "${targets[@]}"; do
  name=${target#fuzz_}
  seeds="$HERE/corpus_$name"
  dict="$HERE/$name.dict"
  max_len=8192
  if [ "$target" = fuzz_parse ]; then
    seeds="$HERE/corpus" dict="$HERE/ctl.dict" max_len=4096
  fi
  args=(-seed=1 -runs="$RUNS" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048
        -artifact_prefix="$ARTIFACTS/$name-" -print_final_stats=1)
  [ -f "$dict" ] && args+=(-dict="$dict")
  dirs=("$WORK/$name")
  [ -d "$seeds" ] && dirs+=("$seeds")
  mkdir -p "$WORK/$name"
  log="$WORK/$name.log"
  start=$(date +%s)
  if ! "$BUILD/tests/fuzz/$target" "${args[@]}" "${dirs[@]}" >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    unit=$(grep -o 'Test unit written to .*' "$log" | tail -n 1 | cut -d' ' -f5- || true)
    echo "fuzz smoke: $target FAILED (log: $log)" >&2
    [ -n "$unit" ] && echo "fuzz smoke: reproduce with $BUILD/tests/fuzz/$target $unit" >&2
    exit 1
  fi
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 || true)
  seeded=0
  [ -d "$seeds" ] && seeded=$(ls "$seeds" | wc -l)
  echo "fuzz smoke: $target ok ($RUNS runs, $seeded seeds, ${cov:-cov: ?}," \
    "$(($(date +%s) - start)) s)"
done
