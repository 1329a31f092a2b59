#!/usr/bin/env bash
# Runs the design-space studies of docs/exploration.md and draws their figures: each study's
# sweep (sweeps/<study>.json) into out/<study>/, then its plots into docs/images/. A study
# whose sweep is already done with the same inputs is not run again (--resume).
#   scripts/studies.sh [-j N] [STUDY...]     (default: every study, -j 2)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=2
if [ "${1:-}" = "-j" ]; then
  jobs=$2
  shift 2
fi
hsvsim=${HSVSIM:-build/hsvsim}
plot() { /usr/bin/python3 scripts/plot_sweep.py "$@" --print; }
images=docs/images

sweep() {
  "$hsvsim" sweep "sweeps/$1.json" -j "$jobs" --resume --out "out/$1"
}

tile-size() {
  sweep tile-size
  plot out/tile-size/results.csv --x frame.tile_size --by scene --logx --logy \
    --y shadow_pixels_processed --out $images/study-tile-size-pixels \
    --title "Pixels processed in the shadow pass, H"
  plot out/tile-size/results.csv --x frame.tile_size --by scene --logx --logy \
    --y memory.dram.bytes --out $images/study-tile-size-bandwidth \
    --title "Total DRAM bytes per frame, H"
  for class in stencil z psv delay_stream lighting; do
    plot out/tile-size/results.csv --x frame.tile_size --by scene --logx \
      --y "dram_${class}_read+dram_${class}_written" --out "out/tile-size/$class"
  done
}

psv-cache() {
  sweep psv-cache-grid
  sweep psv-cache-scenes
  sweep psv-cache-ways
  sweep psv-cache-powerplant
  plot out/psv-cache-grid/results.csv --x cache.psv.size_bytes --by cache.psv.line_bytes \
    --where scene=knights --logx --logy --y memory.dram.bytes_read.psv+memory.dram.bytes_written.psv \
    --ylabel "PSV bytes read + written per frame" --out $images/study-psv-cache-grid-knights --title "PSV traffic, knights frame 4, H (4 ways)"
  plot out/psv-cache-grid/results.csv --x cache.psv.size_bytes --by cache.psv.line_bytes \
    --where scene=amphitheater --logx --logy --y memory.dram.bytes_read.psv+memory.dram.bytes_written.psv \
    --ylabel "PSV bytes read + written per frame" --out $images/study-psv-cache-grid-amphitheater \
    --title "PSV traffic, amphitheater frame 4, H (4 ways)"
  plot out/psv-cache-scenes/results.csv --x cache.psv.size_bytes --by scene --logx --logy \
    --y memory.dram.bytes_read.psv+memory.dram.bytes_written.psv --ylabel "PSV bytes read + written per frame" \
    --out $images/study-psv-cache-scenes \
    --title "PSV traffic per scene, frame 4, H (64-byte lines, 4 ways)"
  plot out/psv-cache-ways/results.csv --x cache.psv.ways --by stage1.shared_sample \
    --where scene=powerplant --logx --y memory.dram.bytes_read.psv+memory.dram.bytes_written.psv \
    --ylabel "PSV bytes read + written per frame" --out $images/study-psv-cache-ways --title "PSV traffic, powerplant frame 4, H (2 kB)"
  plot out/psv-cache-powerplant/results.csv --x cache.psv.size_bytes --y memory.dram.bytes \
    --out out/psv-cache-powerplant/total
}

delay-stream() {
  sweep delay-stream
  plot out/delay-stream/results.csv --x memory_map.delay_stream_bytes --by scene --logx \
    --y stage2.volumes_overflowed --out $images/study-delay-stream-overflows \
    --title "Volumes overflowed, frame 4, H"
  plot out/delay-stream/results.csv --x memory_map.delay_stream_bytes --by scene --logx \
    --logy --y shadow_pixels_processed --out $images/study-delay-stream-pixels \
    --title "Pixels processed in the shadow pass, frame 4, H"
}

psv-buffers() {
  sweep psv-buffers
  plot out/psv-buffers/results.csv --x memory_map.psv_buffers --by scene --logx \
    --y stage1.stalled_time --out $images/study-psv-buffers-stalls \
    --title "Stage 1 stalled, frame 4, H (ns)"
  plot out/psv-buffers/results.csv --x memory_map.psv_buffers --by scene --logx --logy \
    --y simulated_time.shadow --out $images/study-psv-buffers-time \
    --title "Shadow pass, frame 4, H (simulated ns)"
}

dram-preset() {
  sweep dram-preset
  for scene in knights powerplant; do
    plot out/dram-preset/results.csv --x dram.preset --where scene=$scene --logy \
      --y simulated_time.prepass+simulated_time.shadow+simulated_time.lighting \
      --ylabel "frame time (simulated ns)" --out $images/study-dram-preset-$scene --title "Frame time, $scene frame 4 (simulated ns)"
  done
}

submission-order() {
  sweep submission-order
  for scene in knights powerplant; do
    plot out/submission-order/results.csv --x volume_order --by triangle_order \
      --where scene=$scene --y tiles_fs_skipped --out $images/study-order-fs-$scene \
      --title "Tiles skipped by FS, $scene frame 4, H"
    plot out/submission-order/results.csv --x volume_order --by triangle_order \
      --where scene=$scene --y memory.dram.bytes_read.psv+memory.dram.bytes_written.psv \
      --ylabel "PSV bytes read + written per frame" --out $images/study-order-psv-$scene --title "PSV traffic, $scene frame 4, H"
  done
  plot out/submission-order/results.csv --x volume_order --by triangle_order \
    --where scene=powerplant --y shadow_pixels_processed --out out/submission-order/pixels
}

resolution() {
  sweep resolution
  for scene in knights powerplant sponza; do
    plot out/resolution/results.csv --x resolution --where scene=$scene --logy \
      --y shadow_pixels_processed --out $images/study-resolution-$scene \
      --title "Pixels processed in the shadow pass, $scene frame 4"
  done
  plot out/resolution/results.csv --x resolution --by scene --where algorithm=h --logy \
    --y shadow_pixels_processed --out out/resolution/h
  plot out/resolution/results.csv --x resolution --by scene --where algorithm=db --logy \
    --y shadow_pixels_processed --out out/resolution/db
}

studies=("$@")
[ "${#studies[@]}" -gt 0 ] || studies=(tile-size psv-cache delay-stream psv-buffers dram-preset
  submission-order resolution)
for study in "${studies[@]}"; do
  case "$study" in
    tile-size | psv-cache | delay-stream | psv-buffers | dram-preset | submission-order | resolution)
      echo "== $study" >&2
      "$study"
      ;;
    *)
      echo "studies: unknown study $study" >&2
      exit 2
      ;;
  esac
done
