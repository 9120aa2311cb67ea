#!/usr/bin/env bash
# Fuzz smoke: builds each libFuzzer target (clang-14, ASan and UBSan) in its own build
# directory and runs it over its seed corpus plus a bounded, deterministic number of
# generated inputs. Exits non-zero on any crash, hang, leak or sanitizer report, leaving
# the input that caused it in $BUILD/fuzz-artifacts/NAME-….
# Idempotent; quick when already built.
#
#   FUZZ_BUILD_DIR  build directory (default build-fuzz)
#   FUZZ_RUNS       generated inputs to run (default 20000)
set -euo pipefail
cd "$(dirname "$0")/../.."

BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
RUNS=${FUZZ_RUNS:-20000}
HERE=tests/fuzz

if [ ! -f "$BUILD/build.ninja" ] || ! grep -q '^CTL_FUZZ:BOOL=ON$' "$BUILD/CMakeCache.txt"; then
  mkdir -p "$BUILD"
  if ! CC=clang-14 CXX=clang++-14 cmake -S . -B "$BUILD" -G Ninja \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCTL_FUZZ=ON >"$BUILD/configure.log" 2>&1; then
    cat "$BUILD/configure.log" >&2
    echo "fuzz smoke: configure failed" >&2
    exit 1
  fi
fi
# Every fuzz target in tests/fuzz (fuzz_NAME.cpp; as campaign.sh finds them, so targets
# added later join in): the front end (fuzz_parse), the table reader, the Appendix A model
# reader, the frame-list and output-pattern parsers. Each is built and run the same way,
# over its own seeds (corpus_NAME; fuzz_parse: corpus) and dictionary (NAME.dict;
# fuzz_parse: ctl.dict). A fresh working corpus each time: every run starts from the seeds
# alone (-seed=1 fixes the mutations; the seeds are read, never written).
WORK="$BUILD/fuzz-work"
ARTIFACTS="$BUILD/fuzz-artifacts"
rm -rf "$WORK"
mkdir -p "$WORK" "$ARTIFACTS"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

for src in "$HERE"/fuzz_*.cpp; do
  target=$(basename "$src" .cpp)
  name=${target#fuzz_}
  seeds="$HERE/corpus_$name" dict="$HERE/$name.dict" max_len=8192
  [ "$target" = fuzz_parse ] && seeds="$HERE/corpus" dict="$HERE/ctl.dict" max_len=4096
  if ! cmake --build "$BUILD" -j2 --target "$target" >"$BUILD/build-$target.log" 2>&1; then
    cat "$BUILD/build-$target.log" >&2
    echo "fuzz smoke: $target: build failed" >&2
    exit 1
  fi
  mkdir -p "$WORK/$name"
  start=$(date +%s)
  if ! "$BUILD/tests/fuzz/$target" -seed=1 -runs="$RUNS" -max_len="$max_len" -timeout=10 \
      -rss_limit_mb=2048 -dict="$dict" -artifact_prefix="$ARTIFACTS/$name-" \
      -print_final_stats=1 "$WORK/$name" "$seeds" >"$WORK/$name.log" 2>&1; then
    tail -n 60 "$WORK/$name.log" >&2
    unit=$(grep -o 'Test unit written to .*' "$WORK/$name.log" | tail -n 1 | cut -d' ' -f5- || true)
    echo "fuzz smoke: $target FAILED (log: $WORK/$name.log)" >&2
    [ -n "$unit" ] && echo "fuzz smoke: reproduce with $BUILD/tests/fuzz/$target $unit" >&2
    exit 1
  fi
  cov=$(grep -o 'cov: [0-9]*' "$WORK/$name.log" | tail -n 1 || true)
  echo "fuzz smoke: $target ok ($RUNS runs, $(ls "$seeds" | wc -l) seeds," \
    "${cov:-cov: ?}, $(($(date +%s) - start)) s)"
done
