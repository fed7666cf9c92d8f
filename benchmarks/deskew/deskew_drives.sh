#!/bin/bash
# Deskew against the target (core/odometry/deskew.hpp): simulated HDL-32E drives at 10 Hz with motion distortion
# and moving traffic, each point-wise method scan-to-scan and scan-to-model, with and without --deskew, beside
# A-LOAM (the feature-wise method with the lowest RPE on these drives). A frame fails when its motion from the
# previous frame is more than 0.2 m or 2 deg off the truth. One Markdown row per run (benchmarks/RESULTS.md).
# Usage: deskew_drives.sh [CANYON_BINARY] [WORK_DIR] [FRAMES] [METHODS] [THREADS]
set -euo pipefail
canyon=${1:-build/bin/canyon}
work=${2:-/tmp/canyon_deskew}
frames=${3:-200}
methods=${4:-gicp vgicp}
threads=${5:-2}
python=/usr/bin/python3
export PYTHONPATH="$(cd "$(dirname "$0")/../support" && pwd)${PYTHONPATH:+:$PYTHONPATH}"  # frame_errors.py
mkdir -p "$work"
echo "| preset | seed | method | target | deskew | RPE t mm | RPE r deg | APE m | worst frame m | failed frames | frame mean ms |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
row() {
  $python - "$@" <<'PY'
import json, sys
from frame_errors import frame_errors
seq, out, label = sys.argv[1], sys.argv[2], sys.argv[3]
failed, compared, worst = frame_errors(seq, out)
s = json.load(open(out + '/summary.json'))
a = s['accuracy']
print('| %s | %.2f | %.4f | %.3f | %.3f | %d of %d | %.1f |' % (
    label, 1000 * a['rpe_translation_m']['rmse'], a['rpe_rotation_deg']['rmse'], a['ape_translation_m']['rmse'],
    worst, failed, compared, s['time_ms']['total']['mean']))
PY
}
for preset in canyon open; do
  seed=4
  seq=$work/$preset-$seed
  [ -d "$seq" ] || "$canyon" simulate --preset $preset --frames "$frames" --seed $seed -o "$seq" > /dev/null
  for m in $methods; do
    for target in scan model; do
      for deskew in off on; do
        out=$work/runs/$preset-$seed/$m-$target-$deskew
        extra=()
        [ $target = model ] && extra+=(--scan-to-model)
        [ $deskew = on ] && extra+=(--deskew)
        "$canyon" odometry "$seq" --backend cpu --threads "$threads" --method "$m" "${extra[@]}" -o "$out" > /dev/null
        row "$seq" "$out" "$preset | $seed | $m | $target | $deskew"
      done
    done
  done
  out=$work/runs/$preset-$seed/aloam
  "$canyon" odometry "$seq" --backend cpu --threads "$threads" --method aloam -o "$out" > /dev/null
  row "$seq" "$out" "$preset | $seed | aloam | its map | no (as A-LOAM)"
done
