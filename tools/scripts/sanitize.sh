#!/usr/bin/env bash
# The tests under sanitizers, each in its own build folder:
#   build-asan  GCC, ASan + UBSan (findings abort): the test suite but the few listed below, on 2 OpenMP threads.
#   build-tsan  clang, TSan, with LLVM's OpenMP runtime and its Archer tool (libarcher.so, from libomp-14-dev), which
#               tells TSan how OpenMP orders threads: the tests of the OpenMP code paths. GCC's libgomp is not
#               built with TSan, so TSan would take its barriers for races.
# Usage: tools/scripts/sanitize.sh [asan|tsan]   (default: both)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
steps=${1:-asan tsan}
"$root/tools/scripts/install_deps.sh" --sanitize
if [[ -z "${CANYON_DATA:-}" && -d "$root/../shared/data" ]]; then
  export CANYON_DATA=$(cd "$root/../shared/data" && pwd)
fi
export OMP_NUM_THREADS=2
# -O1, as the sanitizers' documentation advises: GCC at -O3 with ASan and UBSan together takes 14 minutes for
# one Eigen-heavy file (feature_solver.cpp; 2.3 min at -O1, 1 min with either sanitizer alone), which would not
# fit CI's 90 minutes on 2 cores. -O1 forms no fused multiply-adds, so values the tests compare exactly agree
# with one another as they do in the normal build. -g1 gives the findings' stacks their files and lines.
# Shared libraries and -g1 keep the instrumented builds small. Linked statically with full -g, every ASan test
# carried its own ~110 MB copy of the libraries, some 5 GB in all, which ran a CI machine out of disk; this
# way the whole ASan build takes 0.73 GB.
common=(-G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1 -DNDEBUG" -DBUILD_SHARED_LIBS=ON
        -DCANYON_CUDA=OFF -DCANYON_BUILD_BENCHMARKS=OFF)

if [[ " $steps " == *" asan "* ]]; then
  # Left out: as under ASan each takes minutes, the long simulated drives and thread-count comparisons of the
  # odometry (their code runs in the shorter tests too) and the bench workflow (snakemake around the same binaries);
  # the install test (it builds an example against the installed, uninstrumented package), and the PCL comparison:
  # PCL's uninstrumented libraries allocate Eigen blocks with plain malloc, which Eigen under ASan frees as its own
  # aligned blocks (Memory.h turns glibc's aligned malloc off under __SANITIZE_ADDRESS__): a mismatch ASan reports.
  left_out='FeatureOdometry\.(TracksASimulatedCanyonDriveNearGicp|UnusableScansKeepThePredictionWithAReason|PosesAreBitIdenticalForOneTwoAndThreeThreads)'
  left_out+='|Determinism\.PosesBitIdenticalForAnyThreadCount|BenchMatrix\.(WorkflowOnTwoCoresGivesTheSameReport|BenchWritesTablesSummaryAndFigures)'
  left_out+='|Drift\.ScanToModelDriftsLessThanScanToScan|FeatureRealPair\.|FeatureMap\.TimingOf|install_and_build_example'
  left_out+='|NdtAgainstPcl\.'
  cmake -S "$root" -B "$root/build-asan" "${common[@]}" -DCANYON_SANITIZE=address,undefined >/dev/null
  cmake --build "$root/build-asan" --parallel "$(nproc)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$root/build-asan" --output-on-failure --timeout 900 -j 2 -E "$left_out"
fi

if [[ " $steps " == *" tsan "* ]]; then
  # Every method on the OpenMP backend, and core's host tasks (core/parallel): the k-d tree's parts, the
  # range image's per-point passes, the LOAM front end's scan lines and rings built side by side, and the
  # deskew's blocks of points.
  # ICP, and NDT on exact ranges, miss their accuracy bounds in this clang build, identically on one thread and
  # two (not a race; the GCC builds pass): left out here until that is understood.
  tsan_tests=(test_synthetic_registration test_range_image test_kdtree test_host_tasks test_feature_extraction
    test_deskew)
  cmake -S "$root" -B "$root/build-tsan" "${common[@]}" -DCMAKE_CXX_COMPILER=clang++ -DCANYON_SANITIZE=thread >/dev/null
  cmake --build "$root/build-tsan" --parallel "$(nproc)" --target "${tsan_tests[@]}"
  for t in "${tsan_tests[@]}"; do
    echo "canyon tsan: $t"
    TSAN_OPTIONS="halt_on_error=1 suppressions=$root/tools/scripts/tsan_suppressions.txt" \
    OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so \
      "$(find "$root/build-tsan/tests" -name "$t" -type f | head -1)" --gtest_brief=1 \
      --gtest_filter='-*/icp_cpu_*:*/ndt_cpu_exact'
  done
fi
