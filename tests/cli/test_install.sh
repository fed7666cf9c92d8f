#!/usr/bin/env bash
# Installs canyon to a temporary prefix, builds the README's example program against it with
# find_package(canyon), and runs it on a small generated sequence. Then moves the install elsewhere and runs
# canyon bench from there: the installed program finds its report renderer relative to itself.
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

moved=$(mktemp -d)
trap 'rm -rf "$prefix" "$work" "$moved"' EXIT
mv "$prefix" "$moved/canyon"
"$moved/canyon/bin/canyon" bench --methods gicp --backends cpu --sequences "$sequence" -o "$work/report" >/dev/null 2>&1
figures=$(ls "$work/report/figures"/*.png | wc -l)
echo "moved install: canyon bench drew $figures figures"
test "$figures" -ge 4
