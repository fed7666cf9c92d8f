#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang in build-fuzz, seeds each from $CANYON_DATA (small cuts) and
# inputs written by tests/fuzz/make_corpus.py, and runs each for SECONDS_PER_TARGET (default 60). Prints each
# target's runs; fails on a crash, leak or timeout, keeping the input that did it in build-fuzz/crashes/TARGET/.
# Usage: tools/scripts/fuzz.sh [SECONDS_PER_TARGET]
set -euo pipefail
seconds=${1:-60}
root=$(cd "$(dirname "$0")/../.." && pwd)
"$root/tools/scripts/install_deps.sh" --sanitize
if [[ -z "${CANYON_DATA:-}" && -d "$root/../shared/data" ]]; then
  export CANYON_DATA=$(cd "$root/../shared/data" && pwd)
fi
targets=(fuzz_pcd fuzz_ply fuzz_kitti_bin fuzz_trajectory fuzz_times_txt fuzz_config fuzz_ros1_bag fuzz_velodyne_pcap
         fuzz_mcap)
build="$root/build-fuzz"
# Shared libraries and -g1 (files and lines in the findings' stacks), as in sanitize.sh: one copy of canyon on disk.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" -DBUILD_SHARED_LIBS=ON -DCANYON_FUZZ=ON \
      -DCANYON_CUDA=OFF -DCANYON_BUILD_TESTS=OFF -DCANYON_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" --parallel "$(nproc)" --target "${targets[@]}"

# The corpora grow while the fuzzers run; they live outside the repository and go at the end.
corpus=$(mktemp -d "${TMPDIR:-/tmp}/canyon-corpus.XXXXXX")
trap 'rm -rf "$corpus"' EXIT
/usr/bin/python3 "$root/tests/fuzz/make_corpus.py" "$corpus"
failed=()
for t in "${targets[@]}"; do
  mkdir -p "$corpus/$t" "$build/crashes/$t"
  log="$build/crashes/$t.log"
  rc=0
  "$build/tests/fuzz/$t" "$corpus/$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
      -print_final_stats=1 -artifact_prefix="$build/crashes/$t/" >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  printf 'canyon fuzz: %-20s %9s runs, %6s exec/s, %s\n' "$t" "${runs:-?}" "${rate:-?}" \
         "$( ((rc == 0)) && echo ok || echo "FAILED (rc $rc, see $log)")"
  if ((rc != 0)); then
    grep -E "^(==[0-9]+==ERROR|SUMMARY|canyon fuzz:|artifact_prefix|Test unit written)" "$log" | head -5 || true
    failed+=("$t")
  fi
done
if ((${#failed[@]})); then
  echo "canyon fuzz: findings in ${failed[*]}" >&2
  exit 1
fi
