# Sourced by the benchmark scripts.
#   median_wall RUNS LABEL CMD...   runs CMD RUNS times (calling the function before_run first
#                                   when the caller defines one) and prints the median wall time
median_wall() {
  local runs=$1 label=$2
  shift 2
  local times=() t0 t1
  for _ in $(seq "$runs"); do
    if declare -F before_run >/dev/null; then before_run; fi
    t0=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    t1=$(date +%s.%N)
    times+=("$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')")
  done
  printf '%-48s median %.3f s  (runs: %s)\n' "$label" \
    "$(printf '%s\n' "${times[@]}" | sort -g | sed -n "$(((runs + 1) / 2))p")" "${times[*]}"
}
