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
# canyon's ISA flag stays with canyon: the example builds for baseline x86-64 whatever canyon was built for, and
# its poses must be the installed CLI's (a struct laid out differently on the two sides would garble them).
if grep -rq -- '-march' "$prefix"/lib*/cmake/canyon/; then
  echo "the installed CMake package passes an -march flag to dependants:"; grep -r -- '-march' "$prefix"/lib*/cmake/canyon/
  exit 1
fi
isa=()
[[ "$(uname -m)" == x86_64 ]] && isa=(-DCMAKE_CXX_FLAGS=-march=x86-64)
cmake -S "$source_dir/tools/example" -B "$work" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  "${isa[@]}" >/dev/null
cmake --build "$work" >/dev/null
"$work/minimal_odometry" "$sequence" > "$work/out.txt"
lines=$(wc -l < "$work/out.txt")
echo "example printed $lines poses"
test "$lines" -ge 3
"$prefix/bin/canyon" odometry "$sequence" -o "$work/cli" >/dev/null 2>&1
awk '{printf "%.4f %.4f %.4f\n", $4, $8, $12}' "$work/cli/poses_kitti.txt" > "$work/cli.txt"
awk '{print $3, $4, $5}' "$work/out.txt" > "$work/example.txt"
if ! cmp -s "$work/cli.txt" "$work/example.txt"; then
  echo "the example's poses differ from the installed CLI's:"; paste "$work/example.txt" "$work/cli.txt"
  exit 1
fi
echo "example (built for ${isa[*]:-the default ISA}) and CLI agree on every pose"

moved=$(mktemp -d)
trap 'rm -rf "$prefix" "$work" "$moved"' EXIT
mv "$prefix" "$moved/canyon"
"$moved/canyon/bin/canyon" bench --methods gicp --backends cpu --sequences "$sequence" -o "$work/report" >/dev/null 2>&1
figures=$(ls "$work/report/figures"/*.png | wc -l)
echo "moved install: canyon bench drew $figures figures"
test "$figures" -ge 4
