#!/usr/bin/env bash
# Wall time of the paper study (configs/study_paper.yaml, 30 points) as one process, as one MPI
# rank and as two MPI ranks on this machine (median of 3 runs each), and the size of its output.
# Results go to out/bench/mpi_study.txt.
#   scripts/benchmark-mpi.sh [BUILD_DIR]    default build/ci (a Release build with MPI)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/ci}/mfswarm
out=out/bench
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI runs as root

source scripts/median_wall.sh
before_run() { rm -rf "$tmp/study.h5" "$tmp/study.points"; }  # each run starts a new sweep
study=(sweep --config configs/study_paper.yaml --quiet -o "$tmp/study.h5")
{
  echo "== configs/study_paper.yaml, $(nproc) cores"
  median_wall 3 "one process (2 threads)" "$bin" "${study[@]}"
  median_wall 3 "mpirun -n 1" mpirun -n 1 "$bin" "${study[@]}"
  median_wall 3 "mpirun -n 2 (1 thread per rank)" mpirun -n 2 "$bin" "${study[@]}"
  echo "output: $(du -sb "$tmp/study.h5" "$tmp/study.points" | awk '{s += $1} END {printf "%.1f MB", s / 1e6}') " \
    "(index $(du -b "$tmp/study.h5" | cut -f1) B, $(ls "$tmp/study.points" | wc -l) point files)"
  "$bin" sweep --config configs/study_paper.yaml --quiet --keep-policies -o "$tmp/full.h5" \
    >/dev/null 2>&1
  echo "with --keep-policies: $(du -sb "$tmp/full.h5" "$tmp/full.points" | awk '{s += $1} END {printf "%.1f MB", s / 1e6}')"
} | tee "$out/mpi_study.txt"
