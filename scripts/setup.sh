#!/usr/bin/env bash
# Set-up for vfsim on Debian 12: install the Debian packages that are missing (apt-get), then
# configure and build a Release tree in build/. Used by scripts/run.sh, scripts/test.sh and
# .ci/run, so a fresh machine and CI go through the same steps.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make pkg-config            # toolchain
  clang                                # the second compiler (clang 14): scripts/test-clang.sh
  clang-format                         # the source style (.clang-format): scripts/check-format.sh
  libeigen3-dev                        # dense small tensors, sparse matrices
  libsuitesparse-dev                   # KLU sparse direct LU
  libspectra-dev                       # Krylov eigensolvers (vfsim modal, onset: shift-invert Lanczos/Arnoldi)
  libboost-dev libboost-filesystem-dev # Boost.DLL plugin loading (needs Boost.Filesystem)
  libtomlplusplus-dev                  # TOML input decks
  catch2                               # unit tests
  libopenmpi-dev openmpi-bin           # `mpirun -np N vfsim sweep` (libvfsim_mpi, tests/sweep)
  python3                              # test drivers (standard library only)
  python3-jsonschema                   # tests/schema: the shipped decks against `vfsim schema`
  python3-matplotlib                   # `vfsim plot`: the figures (Debian's matplotlib, numpy)
  binutils                             # nm/ldd checks of the plugin ABI
  libsndfile1-dev                      # sound.wav of the radiated pressure (plugins/postprocessors/sound)
  sox                                  # tests/tract: `sox --i` reads sound.wav back (rate, duration)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
