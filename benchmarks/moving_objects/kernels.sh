#!/bin/bash
# Robust kernels against traffic (issue 12, item 5): simulated HDL-32E drives at 10 Hz with moving traffic and
# motion distortion, each point-wise method deskewed, with each kernel; evo-style RPE (1 frame) and SE(3)-aligned
# APE from summary.json, and the mean frame time. One Markdown row per run (benchmarks/RESULTS.md).
# Usage: kernels.sh [CANYON_BINARY] [WORK_DIR] [FRAMES] [METHODS] [THREADS]
set -euo pipefail
canyon=${1:-build/bin/canyon}
work=${2:-/tmp/canyon_kernels}
frames=${3:-200}
methods=${4:-gicp vgicp}
threads=${5:-2}
python=/usr/bin/python3
mkdir -p "$work"
echo "| preset | seed | method | kernel | RPE rmse mm | APE rmse m | iterations mean | frame mean ms |"
echo "|---|---|---|---|---|---|---|---|"
for preset in canyon open; do
  seed=4
  seq=$work/$preset-$seed
  [ -d "$seq" ] || "$canyon" simulate --preset $preset --frames "$frames" --seed $seed -o "$seq" > /dev/null
  for m in $methods; do
    for kernel in none:1 huber:0.3 geman-mcclure:1; do
      out=$work/runs/$preset-$seed/$m-${kernel/:/-}
      "$canyon" odometry "$seq" --backend cpu --threads "$threads" --method "$m" --deskew \
        --robust-kernel "${kernel%:*}" --kernel-scale "${kernel#*:}" -o "$out" > /dev/null
      $python - "$out" "$preset" "$seed" "$m" "${kernel%:*} ${kernel#*:}" <<'PY'
import csv, json, sys
out, preset, seed, method, kernel = sys.argv[1:6]
s = json.load(open(out + '/summary.json'))
a = s['accuracy']
its = [float(r['iterations']) for r in csv.DictReader(open(out + '/frames.csv'))]
print('| %s | %s | %s | %s | %.2f | %.3f | %.1f | %.1f |' % (
    preset, seed, method, kernel, 1000 * a['rpe_translation_m']['rmse'], a['ape_translation_m']['rmse'],
    sum(its) / len(its), s['time_ms']['total']['mean']))
PY
    done
  done
done
