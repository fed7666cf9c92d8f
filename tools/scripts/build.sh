#!/usr/bin/env bash
# Configures and builds canyon in build/ (Release). Extra arguments go to cmake, e.g. -DCANYON_CUDA=OFF.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$root/build" --parallel "$(nproc)"
