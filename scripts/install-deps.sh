#!/usr/bin/env bash
# Installs the Debian packages Tunica builds and runs with (TOOLCHAIN.md).
# Idempotent: installs only what is missing, and does nothing when all is there.
# Needs root (or sudo) for apt-get; otherwise prints the command to run.
set -euo pipefail

PACKAGES=(
  g++ cmake pkg-config make git libgtest-dev
  libgmsh-dev gmsh petsc-dev libcgal-dev libvtk9-dev libyaml-cpp-dev
  libeigen3-dev libhdf5-openmpi-dev libtinyxml2-dev libcli11-dev nlohmann-json3-dev libnanoflann-dev
  libssl-dev  # SHA-256 for provenance.json
  python3 python3-matplotlib python3-numpy python3-vtk9
  bsdutils  # script(1): the tests' pseudo-terminal for the in-place progress line
  chromium fonts-liberation  # headless: the case report's test opens its page (docs/report.md)
  clang  # libFuzzer for make fuzz (docs/reliability.md "Fuzzing")
  # An optimized BLAS/LAPACK for MUMPS's dense fronts (Debian's alternatives
  # switch libblas.so.3 to it): the t-junction's LU 190 s -> 33 s. Serial, so
  # that MPI ranks do not oversubscribe the cores with BLAS threads.
  libopenblas0-serial
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "[tunica] install: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "[tunica] install: missing ${#missing[@]} packages: ${missing[*]}"
cmd=(apt-get install -y --no-install-recommends "${missing[@]}")
if [ "$(id -u)" -eq 0 ]; then
  SUDO=()
elif command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
  SUDO=(sudo)
else
  echo "[tunica] install: not root. Run as root:" >&2
  echo "  apt-get update && DEBIAN_FRONTEND=noninteractive ${cmd[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" apt-get update -q
"${SUDO[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "[tunica] install: done"
