#!/usr/bin/env bash
# Configures and builds mfswarm into a build folder (default: build/).
#   scripts/build.sh [BUILD_DIR] [extra cmake -D options...]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
shift || true
# Ninja when installed (scripts/setup.sh) and the folder is new: it keeps both cores busy across
# targets; a folder configured before keeps its generator (cmake refuses a change).
generator=()
command -v ninja >/dev/null 2>&1 && [ ! -f "$dir/CMakeCache.txt" ] && generator=(-G Ninja)
cmake -S . -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$dir" -j "$(nproc)"
