#!/usr/bin/env bash
# Measures mfswarm: every Google Benchmark target (bench/bench_*.cpp; 5 repetitions, median), then
# whole runs of the CLI (5 runs each, median wall time). Results go to out/bench/.
#   scripts/benchmark.sh [FILTER]    FILTER: a regex passed to --benchmark_filter
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh build/release
out=out/bench
mkdir -p "$out"
filter=${1:-.}

for b in build/release/bench_*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "== $name"
  "$b" --benchmark_filter="$filter" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_out="$out/$name.json" --benchmark_out_format=json | grep -E "median|^-|Benchmark"
done

# Whole runs: median wall time of 5.
source scripts/median_wall.sh
bin=build/release/mfswarm
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
{
  echo "== whole runs"
  median_wall 5 "solve paper.yaml (gamma 10)" $bin solve --config configs/paper.yaml -o "$tmp/p.h5" -q
  median_wall 5 "solve paper_gust.yaml (gamma 10)" $bin solve --config configs/paper_gust.yaml -o "$tmp/g.h5" -q
  median_wall 5 "simulate paper.yaml (50 x 100 UAVs, 800 steps)" $bin simulate --config configs/paper.yaml \
    --policy "$tmp/p.h5" -o "$tmp/r.h5" -q
  median_wall 5 "run quick.yaml" $bin run --config configs/quick.yaml -o "$tmp/q.h5" -q
} | tee "$out/whole_runs.txt"
