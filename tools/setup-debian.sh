#!/usr/bin/env bash
# Installs every system package offrisk needs on a fresh Debian 12 machine (run as root).
# Idempotent: apt-get skips what is installed. Debian packages only; nothing is downloaded
# from anywhere else and nothing is vendored.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
packages=(
  build-essential cmake pkg-config   # compiler, CMake 3.25, ctest
  libeigen3-dev                      # Eigen 3.4 (engine)
  libtbb-dev                         # oneTBB (campaign scheduler)
  libsqlite3-dev sqlite3             # SQLite 3.40 (store) and its shell for users
  libfmt-dev                         # fmt 9
  libcli11-dev                       # CLI11 (command line)
  libtomlplusplus-dev                # toml++ 3.3 (input files)
  doctest-dev                        # doctest (tests)
  libbenchmark-dev                   # Google Benchmark (benchmarks)
  openmpi-bin libopenmpi-dev         # OpenMPI 4.1 (offrisk run across machines; optional at build time)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
