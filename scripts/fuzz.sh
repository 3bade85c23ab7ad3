#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang, ASan and UBSan in build/fuzz and runs each for
# SECONDS (default 60), two at a time. Seeds: configs/*.yaml for the config and --set targets,
# value lists for the value-list parser, and for the file readers edits of small valid policy and
# run files (the I/O tests' fixtures).
# Any crash, leak, timeout (a single input over 10 s) or sanitizer report fails the script; the
# input that caused it is kept in build/fuzz/findings/ (turn it into a regression test).
#   scripts/fuzz.sh [SECONDS]
#   scripts/fuzz.sh --fixed    the test command's run: each target a fixed number of inputs
#                              (fixed_inputs below, about 30 s each here) from the seeds alone, with
#                              seed 1: the same inputs in every run of one build, whatever the
#                              machine's speed (a build in another folder may take another path in
#                              the config target: yaml-cpp orders nodes by pointer). SECONDS runs
#                              explore further from the kept corpus instead.
#   scripts/fuzz.sh --build-only [TARGET...]   configure and build the fuzz targets and TARGETs
#                                               (scripts/test.sh builds the unit tests here too,
#                                               so that one instrumented build serves both)
set -euo pipefail
cd "$(dirname "$0")/.."
build_only=0
extra=()
if [ "${1:-}" = --build-only ]; then
  build_only=1
  shift
  extra=("$@")
  set --
fi
fixed=0
if [ "${1:-}" = --fixed ]; then
  fixed=1
  shift
fi
seconds=${1:-60}
# Scratch files of the file-reader target in a folder of their own, in memory where possible.
scratch_root=/dev/shm
[ -d "$scratch_root" ] && [ -w "$scratch_root" ] || scratch_root=${TMPDIR:-/tmp}
TMPDIR=$(mktemp -d "$scratch_root/mfswarm-fuzz.XXXXXX")
export TMPDIR
trap 'rm -rf "$TMPDIR"' EXIT
dir=build/fuzz
targets=(fuzz_config_yaml fuzz_set_override fuzz_value_list fuzz_output_files)

# Ninja as in scripts/build.sh: when installed and the folder is new.
generator=()
command -v ninja >/dev/null 2>&1 && [ ! -f "$dir/CMakeCache.txt" ] && generator=(-G Ninja)
CC=clang CXX=clang++ cmake -S . -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMFSWARM_FUZZ=ON -DMFSWARM_BENCHMARKS=OFF >/dev/null
cmake --build "$dir" -j "$(nproc)" --target "${targets[@]}" "${extra[@]}"
[ "$build_only" = 0 ] || exit 0

# Seed corpora (the corpus folders keep what the fuzzer adds, so later runs start further on).
seeds=$dir/seeds
rm -rf "$seeds" && mkdir -p "$seeds"/{config,set,values,files} "$dir/findings"
cp configs/*.yaml "$seeds/config/"
cp tests/data/*.yaml "$seeds/config/"
i=0
for f in configs/*.yaml; do
  # Each key: value line of a config, under its section, as a --set override.
  awk '/^[a-z_]+:/ {s=$1; sub(":", "", s)} /^  [a-z_0-9]+:/ {k=$1; sub(":", "", k); v=$2;
       print s "." k "=" v}' "$f" > "$seeds/set/$i.txt"
  i=$((i + 1))
done
printf 'mfg.gamma=10\nsim.seed=7\n' > "$seeds/set/a.txt"
printf 'wind.model=ou\ncosts.congestion=gust\nmfg.beta=0.4\n' > "$seeds/set/b.txt"
printf '0.1,1,10\n' > "$seeds/values/a.txt"
printf '0:300:50\n' > "$seeds/values/b.txt"
printf '22.5,100:300:0.5\n1e-3:1e-2:1e-3,gust\n' > "$seeds/values/c.txt"
# The file target's input picks a valid file (byte 0: line policy, plane policy, run, run with its
# policy) and then edits of it (fuzz/fuzz_output_files.cpp); one seed per file, and a few edits.
for k in 0 1 2 3; do printf "\\$(printf '%03o' "$k")" > "$seeds/files/plain$k"; done
printf '\000\001\004\000\001\005' > "$seeds/files/nan"
printf '\002\003\003\001\002\003\002' > "$seeds/files/reshape"
printf '\003\002\002\000\000\001\003' > "$seeds/files/attribute"
# Bits flipped inside a dataset's stored chunks (edit 5), of a line and of a plane policy.
printf '\000\005\005\000\001\002\003' > "$seeds/files/chunk"
printf '\001\011\005\001\002\003\004\002\013\005\000\007\001\005' > "$seeds/files/chunks"

corpus_of() {
  case $1 in
    fuzz_config_yaml) echo config ;;
    fuzz_set_override) echo set ;;
    fuzz_value_list) echo values ;;
    fuzz_output_files) echo files ;;
  esac
}

# Inputs per target in --fixed runs (about 30 s each on this project's 2-core machine).
fixed_inputs() {
  case $1 in
    fuzz_config_yaml) echo 9000 ;;
    fuzz_set_override) echo 3000 ;;
    fuzz_value_list) echo 25000 ;;
    fuzz_output_files) echo 2400 ;;
  esac
}

run_one() {
  local t=$1 c corpus limit
  c=$(corpus_of "$t")
  if [ "$fixed" = 1 ]; then
    corpus=$TMPDIR/corpus/$t  # from the seeds alone
    # -reload=0: no timed re-reads of the corpus folder. Heap addresses reach the mutations
    # through libFuzzer's table of compared values (yaml-cpp orders nodes by pointer), so the run
    # is repeated without address randomisation where the system allows it (setarch -R).
    limit=(-runs="$(fixed_inputs "$t")" -seed=1 -reload=0)
  else
    corpus=$dir/corpus/$t
    limit=(-max_total_time="$seconds" -seed="${MFSWARM_FUZZ_SEED:-1}")
  fi
  mkdir -p "$corpus"
  # -seed: the same mutations every run (MFSWARM_FUZZ_SEED picks others in SECONDS runs), so that
  # a failure can be replayed; -timeout: one input over 10 s is a hang; -rss_limit_mb: more is a memory blow-up. The outer
  # timeout ends a fuzzer whose own hang report stalls (its alarm handler can deadlock in the
  # allocator), so the script itself never hangs.
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 UBSAN_OPTIONS=print_stacktrace=1 \
    "${fixed_address[@]}" timeout -k 10 $((fixed ? 600 : seconds + 120)) "$dir/fuzz/$t" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$dir/findings/$t-" "$corpus" "$seeds/$c" >"$dir/$t.log" 2>&1
}

fixed_address=()
if [ "$fixed" = 1 ]; then
  if setarch "$(uname -m)" -R true 2>/dev/null; then
    fixed_address=(setarch "$(uname -m)" -R)
  else
    echo "fuzz: setarch -R is not permitted here: the fixed inputs may differ slightly from run to run" >&2
  fi
fi

status=0
for ((k = 0; k < ${#targets[@]}; k += 2)); do
  pids=()
  for t in "${targets[@]:k:2}"; do
    run_one "$t" &
    pids+=("$!:$t")
  done
  for p in "${pids[@]}"; do
    if wait "${p%%:*}"; then
      runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$dir/${p#*:}.log" | grep -o '[0-9]*$' || true)
      if [ "$fixed" = 1 ]; then
        echo "fuzz: ${p#*:}: clean for its ${runs:-?} fixed inputs"
      else
        echo "fuzz: ${p#*:}: clean for ${seconds} s (${runs:-?} inputs)"
      fi
    else
      echo "fuzz: ${p#*:}: FAILED; the log is $dir/${p#*:}.log, the input in $dir/findings/" >&2
      tail -40 "$dir/${p#*:}.log" >&2
      status=1
    fi
  done
done
exit $status
