#!/usr/bin/env bash
# The README's test command: installs what is missing, builds (with the Python module), and runs every test on 2
# OpenMP threads.
# Real-scan tests read ../shared/data (beside the repository) when it exists and skip otherwise.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
"$root/tools/scripts/install_deps.sh"
"$root/tools/scripts/build.sh" -DCANYON_PYTHON=ON "$@"
if [[ -z "${CANYON_DATA:-}" && -d "$root/../shared/data" ]]; then
  export CANYON_DATA=$(cd "$root/../shared/data" && pwd)
fi
[[ -n "${CANYON_DATA:-}" ]] && echo "canyon: real data from $CANYON_DATA" || echo "canyon: CANYON_DATA unset, real-scan tests will skip"
export OMP_NUM_THREADS=2
cd "$root/build"
ctest --output-on-failure --timeout 900 -j 2
