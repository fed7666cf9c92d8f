#!/usr/bin/env bash
# Installs canyon to a temporary prefix, builds the README's example program against it with
# find_package(canyon), and runs it on a small generated sequence.
set -euo pipefail
build_dir=$1      # the project's build directory
source_dir=$2     # the project's source directory
sequence=$3       # a sequence directory to run the example on
prefix=$(mktemp -d)
work=$(mktemp -d)
trap 'rm -rf "$prefix" "$work"' EXIT
cmake --install "$build_dir" --prefix "$prefix" >/dev/null
cmake -S "$source_dir/tools/example" -B "$work" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work" >/dev/null
"$work/minimal_odometry" "$sequence" > "$work/out.txt"
lines=$(wc -l < "$work/out.txt")
echo "example printed $lines poses"
test "$lines" -ge 3
