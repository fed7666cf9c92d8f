#!/usr/bin/env bash
# The README's main command: installs what is missing, builds the canyon program (only it and what it links:
# the test command builds the tests and benchmarks), simulates a 300-frame drive through an urban canyon
# (exact ground truth, moving traffic, 30-150 m towers), runs the default odometry on it and prints its
# accuracy and time per frame.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
frames=${FRAMES:-300}
step() { echo "canyon quickstart [$1/4] $2" >&2; }
step 1 "installing the Debian packages that are missing (none if all are there)"
"$root/tools/scripts/install_deps.sh"
step 2 "building the canyon program in build/ (the CPU backend, and the CUDA one where nvcc is found)"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" --target canyon_cli --parallel "$(nproc)"
out="$root/out/quickstart"
rm -rf "$out"
step 3 "simulating a $frames-frame HDL-32E drive through an urban canyon into $out/canyon_drive"
"$root/build/bin/canyon" simulate --preset canyon --frames "$frames" --seed 1 -o "$out/canyon_drive"
step 4 "G-ICP odometry on it, accuracy against the ground truth, into $out/gicp"
"$root/build/bin/canyon" odometry "$out/canyon_drive" -o "$out/gicp"
