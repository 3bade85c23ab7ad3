#!/usr/bin/env bash
# Installs every Debian package mfswarm needs to build, test and draw figures, and its Python module
# (pybind11; pytest for its tests, tqdm for its progress bars, SciPy for examples/tune_gamma.py).
# Non-interactive and idempotent: it calls apt-get only when a package is missing.
# Works as root without sudo; as another user it uses sudo when present.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libfcl-dev libccd-dev libhdf5-dev hdf5-tools zlib1g-dev
  libcli11-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
  libfftw3-dev librandom123-dev libsleef-dev libopenmpi-dev openmpi-bin
  clang libclang-rt-14-dev
  python3 python3-numpy python3-h5py python3-matplotlib python3-xarray python3-h5netcdf
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-tqdm python3-scipy
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
