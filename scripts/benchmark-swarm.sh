#!/usr/bin/env bash
# Whole `mfswarm simulate` runs on the paper's own dense flock, one replication each, with
# UAV-steps/s and peak memory; then the Google Benchmark targets of the flock (bench_sim_step).
#   scripts/benchmark-swarm.sh [RUNS] [SIZES...]    RUNS (default 3) runs per size, median reported
# Line: configs/paper.yaml with geometry.num_uavs = N (a policy solved for each N, `table`
# control, collision engine auto). Plane: the paper plane's initial spread N((210, 150), 30 I) with
# `none` control; its exact count grows like N^1.5 in that crowd (~1.6 us per UAV-step at N = 1e5),
# so the plane runs stop at N = 1e5 and fly 2 s instead of 40 s there. Results go to out/bench/swarm.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
shift || true
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(1000 10000 100000 1000000)
bash scripts/setup.sh >/dev/null
bash scripts/build.sh build/release >/dev/null
bin=build/release/mfswarm
out=out/bench
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# One whole run: prints "wall_s sim_s peak_kb engine".
one_run() {
  /usr/bin/time -f "%e %M" -o "$tmp/time" "$@" >"$tmp/stdout" 2>/dev/null
  local sim engine
  sim=$(sed -n 's/.* in \([0-9.]*\) s ->.*/\1/p' "$tmp/stdout")
  engine=$(sed -n 's/^  collision engine: \([a-z]*\).*/\1/p' "$tmp/stdout")
  read -r wall peak <"$tmp/time"
  echo "$wall $sim $peak $engine"
}

# Median of RUNS whole runs: label, N, steps, command...
measure() {
  local label=$1 n=$2 steps=$3
  shift 3
  local rows=()
  for _ in $(seq "$runs"); do rows+=("$(one_run "$@")"); done
  printf '%s\n' "${rows[@]}" | sort -g -k2 | awk -v label="$label" -v n="$n" -v steps="$steps" \
    -v runs="$runs" '{ w[NR] = $1; s[NR] = $2; m[NR] = $3; e = $4 }
    END { k = int((NR + 1) / 2);
      printf "%-28s N=%-8d engine %-5s sim %8.2f s  %7.2f M UAV-steps/s (whole run %7.2f s, %6.2f M/s)  peak %7.1f MB = %6.0f B/UAV  (median of %d)\n",
        label, n, e, s[k], n * steps / s[k] / 1e6, w[k], n * steps / w[k] / 1e6, m[k] / 1024, m[k] * 1024 / n, runs }'
}

{
  echo "== $(date -u +%F' '%H:%M) UTC, $(nproc) cores (shared machine), median of $runs"
  for n in "${sizes[@]}"; do
    $bin solve --config configs/paper.yaml --set geometry.num_uavs="$n" -o "$tmp/p$n.h5" -q
    measure "paper line, table control" "$n" 801 $bin simulate --config configs/paper.yaml \
      --set geometry.num_uavs="$n" --set sim.replications=1 --policy "$tmp/p$n.h5" \
      -o "$tmp/r.h5"
    rm -f "$tmp/p$n.h5"
  done
  for n in "${sizes[@]}"; do
    [ "$n" -le 100000 ] || continue
    horizon=40
    [ "$n" -lt 100000 ] || horizon=2
    steps=$((horizon * 20 + 1))
    measure "paper plane, none, T=${horizon}s" "$n" "$steps" $bin simulate --config configs/paper.yaml \
      --set geometry.dims=2 --set sim.control=none --set geometry.num_uavs="$n" \
      --set sim.replications=1 --set time.horizon="$horizon" -o "$tmp/r.h5"
  done
} | tee "$out/swarm.txt"

echo "== Google Benchmark: the dense flock and the sparse plane (median of 3)"
build/release/bench_sim_step --benchmark_filter='Flock|SparsePlaneStepGrid' \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/bench_sim_step_swarm.json" --benchmark_out_format=json |
  grep -E "median|^-|Benchmark"

echo "== N = 1e5 on the paper line: time-averaged collision fraction against the MF prediction"
n=100000
$bin solve --config configs/paper.yaml --set geometry.num_uavs=$n -o "$tmp/p.h5" -q
$bin simulate --config configs/paper.yaml --set geometry.num_uavs=$n --set sim.replications=4 \
  --policy "$tmp/p.h5" -o "$tmp/r.h5" -q
py=python3  # Debian's Python has h5py (scripts/setup.sh); another python3 may come first in PATH
/usr/bin/python3 -c 'import h5py, numpy' 2>/dev/null && py=/usr/bin/python3
$py - "$tmp/r.h5" <<'PY' | tee -a "$out/swarm.txt"
import sys, h5py, numpy as np
with h5py.File(sys.argv[1]) as f:
    s = f["summaries/time_avg_collision_fraction"]
    d = f["collision_fraction_mf"]  # times (N - 1)/N: the expectation of the simulated fraction
    mf = float(np.mean(d[()])) * float(d.attrs.get("finite_n_factor", 1.0))
    m, ci = s.attrs["mean"], s.attrs["ci95"]
    print(f"N=1e5, 4 replications, engine {f.attrs.get('collision_engine', '?')}: simulated "
          f"{m:.5f} +- {ci:.5f} (95% CI), MF prediction {mf:.5f}, difference {m - mf:+.5f}: "
          + ("within the CI" if abs(m - mf) <= ci else "OUTSIDE the CI"))
PY
