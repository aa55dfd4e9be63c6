#!/usr/bin/env bash
# Installs the Debian 12 packages ShellSPH needs to build, test and run. Idempotent: prints
# nothing and changes nothing when everything is present; otherwise runs `apt-get update` once
# and installs only what is missing (with sudo when not root).
set -euo pipefail

packages=(
  # toolchain
  cmake g++ make pkg-config ccache
  # formatting check of .ci/run (.clang-format is written for clang-format 14, Debian 12's)
  clang-format
  # core: Eigen, HDF5 (serial), JSON
  libeigen3-dev libhdf5-dev nlohmann-json3-dev
  # GUI and rendering: Qt6, VTK 9 (without its Qt5 module), OSMesa/EGL for headless snapshots
  qt6-base-dev libqt6opengl6-dev libvtk9-dev libosmesa6-dev libegl-dev libegl-mesa0
  libgl1-mesa-dri fonts-dejavu-core
  # tests: X virtual framebuffer for GL tests, benchmarks
  xvfb xauth libbenchmark-dev
  # sparse direct solver (issue 15): CHOLMOD with METIS, an optimised BLAS built for OpenMP
  # (it takes the team of OMP_NUM_THREADS and waits passively like the core; the pthreads build
  # would spin threads of its own beside them). CalculiX for benchmarks/statics.py is not
  # installed here: the script says how.
  libsuitesparse-dev libopenblas0-openmp
  # surface meshes and CAD (issue 14)
  libgmsh-dev
  # animation export (issue 16): ffmpeg encodes `shellsph render --animate` (ffprobe in tests)
  ffmpeg
  # Slurm cluster for the study executor test (issue 17)
  slurm-wlm munge
  # sanitizers (issue 19): GCC's libasan and libubsan come with g++; the fuzzers' clang and
  # libFuzzer only when .ci/fuzz.sh asks for them (SETUP_EXTRA)
)
# shellcheck disable=SC2206
packages+=(${SETUP_EXTRA:-})

# One dpkg-query for all: a package dpkg has never heard of prints no line and counts as missing.
declare -A installed=()
while read -r name status; do
  [[ "$status" == "installed" ]] && installed[${name%%:*}]=1
done < <(dpkg-query -W -f='${Package} ${db:Status-Status}\n' "${packages[@]}" 2>/dev/null || true)
missing=()
for p in "${packages[@]}"; do
  [[ -n "${installed[$p]:-}" ]] || missing+=("$p")
done
((${#missing[@]} == 0)) && exit 0

sudo=()
if [[ "$(id -u)" -ne 0 ]]; then
  if ! command -v sudo >/dev/null; then
    echo "setup: missing packages: ${missing[*]}; run this script as root (no sudo found)" >&2
    exit 1
  fi
  sudo=(sudo)
fi

echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
log=$(mktemp -t shellsph-setup.XXXXXX.log)
export DEBIAN_FRONTEND=noninteractive
if ! { "${sudo[@]}" apt-get update -q &&
       "${sudo[@]}" apt-get install -y -q "${missing[@]}"; } >"$log" 2>&1; then
  tail -n 30 "$log" >&2
  echo "setup: apt-get failed (full log: $log)" >&2
  exit 1
fi
rm -f "$log"
echo "setup: done"
