#!/bin/sh
# Reproduces the paper's Table 1 with the TLM model (docs/results.md): the five walkthroughs
# at 1280x1024 and at 2048x1536, all four algorithms, default configuration, in one timing
# mode. Writes each run's report under OUT/<scene>-<resolution>/ and prints one combined CSV
# on stdout.
# Usage: bench/table1_results.sh [BUILD_DIR [OUT [TIMING [RESOLUTIONS [FRAMES]]]]]
#   TIMING: lt (default) or at; RESOLUTIONS: "1280x1024 2048x1536" (default) or a subset,
#   so that the resolutions can run side by side as separate processes; FRAMES: A..B, the
#   walkthroughs' frames (default: all 8). SCENES in the environment: a subset of the
#   scenes (default: all five).
set -eu
build=${1:-build}
out=${2:-out/table1}
timing=${3:-lt}
resolutions=${4:-1280x1024 2048x1536}
frames=${5:-}
scenes=${SCENES:-simple knights amphitheater powerplant sponza}
mkdir -p "$out"
header=
for resolution in $resolutions; do
  for scene in $scenes; do
    dir="$out/$scene-$resolution"
    "$build/testbench/hsvsim" run --scene "$scene" --resolution "$resolution" --no-images \
      --quiet --set "pipeline.timing=$timing" ${frames:+--frames "$frames"} --out "$dir" \
      > /dev/null 2> "$dir.log" ||
      { cat "$dir.log" >&2; exit 1; }
    if [ -z "$header" ]; then
      header=$(head -n 1 "$dir/report.csv")
      echo "timing,scene,resolution,$header"
    fi
    tail -n +2 "$dir/report.csv" | sed "s/^/$timing,$scene,$resolution,/"
  done
done
