#!/usr/bin/env bash
# Installs the Debian 12 packages canyon builds with, when any is missing. CUDA is never installed: the
# build finds nvcc if the machine has it and builds the CPU backend alone otherwise.
# Usage: tools/scripts/install_deps.sh [--bench] [--sanitize]   (--bench adds PCL, matplotlib and snakemake;
# --sanitize adds clang with libFuzzer and LLVM's OpenMP runtime, for fuzz.sh and sanitize.sh)
set -euo pipefail
packages=(build-essential cmake ninja-build git pkg-config libeigen3-dev libnanoflann-dev libcli11-dev
          nlohmann-json3-dev robin-map-dev liblzf-dev libembree-dev libgtest-dev python3-matplotlib python3-numpy
          snakemake librosbag-storage-dev libpcap-dev libsqlite3-dev libyaml-cpp-dev libzstd-dev liblz4-dev
          libbz2-dev zlib1g-dev python3-rosbag python3-sensor-msgs pybind11-dev python3-dev python3-pytest)
for flag in "$@"; do
  case "$flag" in
    --bench) packages+=(libpcl-dev python3-matplotlib python3-numpy snakemake) ;;
    --sanitize) packages+=(clang libclang-rt-14-dev libomp-14-dev) ;;
    *) echo "install_deps.sh: unknown flag $flag" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "canyon: installing ${missing[*]}" >&2
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
