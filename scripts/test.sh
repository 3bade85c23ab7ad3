#!/usr/bin/env bash
# Sets up everything and runs the whole test suite (the README's test command; .ci/run calls it).
#  1. installs the Debian packages (scripts/setup.sh; nothing when all are present);
#  2. builds with warnings as errors and runs every ctest test;
#  3. builds the ASan + UBSan variant and runs the unit tests under it;
#  4. builds the libFuzzer targets with clang and runs each for 60 s (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)

echo "== build (warnings as errors)"
bash scripts/build.sh build/ci -DMFSWARM_WERROR=ON
echo "== ctest: all tests"
ctest --test-dir build/ci --output-on-failure -j "$jobs" --timeout 600

echo "== build (AddressSanitizer + UndefinedBehaviorSanitizer): the unit-test executables"
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=Release -DMFSWARM_SANITIZE=ON -DMFSWARM_WERROR=ON \
  -DMFSWARM_BENCHMARKS=OFF >/dev/null
cmake --build build/asan -j "$jobs" --target test_core test_config test_channel test_mfg test_sim \
  test_io
echo "== ctest: unit tests under the sanitizers (the CLI and Integration suites ran above)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/asan --output-on-failure -j "$jobs" --timeout 900 -LE cli -E 'Slow|Integration|NOT_BUILT'

echo "== fuzz: every libFuzzer target for 60 s, two at a time (clang, ASan + UBSan)"
bash scripts/fuzz.sh 60
