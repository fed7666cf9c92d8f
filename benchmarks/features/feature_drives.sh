#!/bin/bash
# Every feature-wise method beside G-ICP on three simulated 300-frame HDL-32E drives (open, canyon,
# viaduct): RPE, APE, KITTI drift, final position error, largest z error, and the mean stage times, one
# Markdown row per run (benchmarks/RESULTS.md). Usage: feature_drives.sh [CANYON_BINARY] [WORK_DIR]
set -euo pipefail
canyon=${1:-build/bin/canyon}
work=${2:-/tmp/canyon_feature_drives}
python=/usr/bin/python3
mkdir -p "$work"
methods="gicp $("$canyon" methods | awk -F'|' 'NR > 2 && $5 ~ /^ cpu $/ {gsub(/[ `]/, "", $2); print $2}' | tr '\n' ' ')"
for preset in open canyon viaduct; do
  seq=$work/$preset
  [ -d "$seq" ] || "$canyon" simulate --preset $preset --frames 300 --seed 3 -o "$seq" > /dev/null
  for m in $methods; do
    out=$work/runs/$preset/$m
    "$canyon" odometry "$seq" --backend cpu --threads 2 --method "$m" -o "$out" > /dev/null
    drift=$("$canyon" eval kitti --ref "$seq/groundtruth_kitti.txt" --est "$out/poses_kitti.txt" |
            awk '/^  t_err/{t=$2} /^  r_err/{r=$4; gsub(/\(/, "", r)} END{print t, r}')
    $python - "$seq" "$out" "$preset" "$m" $drift <<'PY'
import json, sys
import numpy as np
seq, out, preset, method, t_err, r_err = sys.argv[1:7]
s = json.load(open(out + '/summary.json'))
a, t = s['accuracy'], s['time_ms']
def positions(path):
    return np.loadtxt(path).reshape(-1, 3, 4)[:, :, 3]
g, e = positions(seq + '/groundtruth_kitti.txt'), positions(out + '/poses_kitti.txt')
z_err = np.abs((e[:, 2] - e[0, 2]) - (g[:, 2] - g[0, 2])).max()
final = np.linalg.norm((e[-1] - e[0]) - (g[-1] - g[0]))
front = t['preprocess']['mean'] + t['features']['mean'] + t['optimize']['mean']
print('| %s | %s | %.4f | %.4f | %.3f | %.2f | %.2f | %.2f | %.3f | %.2f | %.2f | %.2f | %.2f |' % (
    preset, method, a['rpe_translation_m']['rmse'], a['rpe_rotation_deg']['rmse'], a['ape_translation_m']['rmse'],
    float(t_err), float(r_err), final, z_err, front, t['mapping']['mean'], t['mapping']['p99'], t['total']['mean']))
PY
  done
done
