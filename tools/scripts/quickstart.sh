#!/usr/bin/env bash
# The README's main command: installs what is missing, builds canyon, simulates a 300-frame drive through
# an urban canyon (exact ground truth, moving traffic, 30-150 m towers), runs the default odometry on it
# and prints its accuracy and time per frame.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
frames=${FRAMES:-300}
"$root/tools/scripts/install_deps.sh"
"$root/tools/scripts/build.sh"
out="$root/out/quickstart"
rm -rf "$out"
"$root/build/bin/canyon" simulate --preset canyon --frames "$frames" --seed 1 -o "$out/canyon_drive"
"$root/build/bin/canyon" odometry "$out/canyon_drive" -o "$out/gicp"
