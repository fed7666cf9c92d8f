#!/bin/bash
# Recovery on the motion that breaks registration from a prediction (issue 12): simulated HDL-32E drives decimated
# to 2 Hz (--stride 5) with the hand-held shake (20-40 deg and 3-5 m between frames), several seeds, each point-wise
# method scan-to-scan and scan-to-model, recovery on and off. A frame fails when its motion from the previous frame
# is more than 0.2 m or 2 deg off the truth. One Markdown row per run (benchmarks/RESULTS.md).
# The sweeps are simulated without motion distortion: a shake of up to 90 deg/s bends a 0.1 s sweep by several
# degrees, which only a per-point motion model (an IMU) could undo at 2 Hz.
# Usage: hard_motion.sh [CANYON_BINARY] [WORK_DIR] [FRAMES] [METHODS] [THREADS] [RECOVERY] [CONFIG]
#   RECOVERY: "true false" (default), "true" or "false"; CONFIG: more JSON members for every run, e.g.
#   '"robust_kernel": {"type": "huber", "scale": 0.3}', written into each run's config.
set -euo pipefail
canyon=${1:-build/bin/canyon}
work=${2:-/tmp/canyon_hard_motion}
frames=${3:-60}
methods=${4:-gicp vgicp}
threads=${5:-2}
recoveries=${6:-true false}
config_extra=${7:-}
tag=$(echo "$config_extra" | md5sum | cut -c1-8)  # runs with different configs keep apart
python=/usr/bin/python3
export PYTHONPATH="$(cd "$(dirname "$0")/../support" && pwd)${PYTHONPATH:+:$PYTHONPATH}"  # frame_errors.py
mkdir -p "$work"
echo "| preset | seed | method | target | recovery | failed frames | ok / degenerate / recovered / failed | APE rmse m | recovery median ms | frame mean ms |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for preset in open canyon; do
  for seed in 1 2 3; do
    seq=$work/$preset-$seed
    [ -d "$seq" ] || "$canyon" simulate --preset $preset --frames "$frames" --seed $seed --stride 5 --handheld \
                       --no-distortion -o "$seq" > /dev/null
    for m in $methods; do
      for target in scan model; do
        for recovery in $recoveries; do
          out=$work/runs/$preset-$seed/$m-$target-$recovery-$tag
          config=$work/config-$recovery-$tag.json
          echo "{\"recovery\": {\"enabled\": $recovery}${config_extra:+, $config_extra}}" > "$config"
          extra=()
          [ $target = model ] && extra=(--scan-to-model)
          "$canyon" odometry "$seq" --backend cpu --threads "$threads" --method "$m" --config "$config" "${extra[@]}" \
            -o "$out" > /dev/null
          $python - "$seq" "$out" "$preset" "$seed" "$m" "$target" "$recovery" <<'PY'
import json, sys
from frame_errors import frame_errors
seq, out, preset, seed, method, target, recovery = sys.argv[1:8]
failed, compared, _ = frame_errors(seq, out)
s = json.load(open(out + '/summary.json'))
v, r = s['verdicts'], s['recovery']
print('| %s | %s | %s | %s | %s | %d of %d | %d / %d / %d / %d | %.3f | %s | %.1f |' % (
    preset, seed, method, target, 'on' if recovery == 'true' else 'off', failed, compared, v['ok'],
    v['degenerate'], v['recovered'], v['failed'], s['accuracy']['ape_translation_m']['rmse'],
    '%.1f (%d frames)' % (r['median_ms'], r['frames']) if r['frames'] else '-', s['time_ms']['total']['mean']))
PY
        done
      done
    done
  done
done
