#!/usr/bin/env bash
# Sets up everything and runs the whole test suite (the README's test command; .ci/run calls it).
#  1. installs the Debian packages (scripts/setup.sh; nothing when all are present);
#  2. builds with warnings as errors and runs every ctest test;
#  3. builds the unit tests and the libFuzzer targets with clang, ASan and UBSan (one build),
#     and runs the unit tests under the sanitizers;
#  4. runs each libFuzzer target on a fixed set of inputs, about 30 s each (scripts/fuzz.sh --fixed:
#     the same inputs on every machine; longer exploring runs: scripts/fuzz.sh SECONDS).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)

echo "== build (warnings as errors)"
bash scripts/build.sh build/ci -DMFSWARM_WERROR=ON
echo "== ctest: all tests"
ctest --test-dir build/ci --output-on-failure -j "$jobs" --timeout 600

# Steps 3 and 4 share one clang build (build/fuzz): every layer compiled with ASan, UBSan and
# libFuzzer's coverage instrumentation, so the library is compiled once for both.
echo "== build (clang, AddressSanitizer + UndefinedBehaviorSanitizer): unit tests and fuzz targets"
bash scripts/fuzz.sh --build-only test_core test_airframe test_config test_channel test_policy test_mfg test_sim test_io test_study
echo "== ctest: unit tests under the sanitizers (the CLI and Integration suites ran above)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/fuzz --output-on-failure -j "$jobs" --timeout 900 -LE cli -E 'Slow|Integration|NOT_BUILT'

echo "== fuzz: every libFuzzer target on its fixed inputs, two at a time"
bash scripts/fuzz.sh --fixed
echo "== all passed in $((SECONDS / 60)) min $((SECONDS % 60)) s"
