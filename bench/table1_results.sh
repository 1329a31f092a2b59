#!/bin/sh
# Reproduces the paper's Table 1 with the TLM model (docs/results.md): the five walkthroughs
# at 1280x1024 and at 2048x1536, all four algorithms, default configuration, in one timing
# mode. Each (scene, resolution, algorithm) is its own run, written to
# OUT/<scene>-<resolution>/<algorithm>/ (report.csv, stats.json; the log beside it), so that
# parts of the set can run side by side or later into the same OUT; the algorithms'
# pipelines are independent, so a run of one algorithm gives the same figures as a run of
# all four. scripts/table1_markdown.py turns OUT into the tables.
# Usage: bench/table1_results.sh [BUILD_DIR [OUT [TIMING [RESOLUTIONS [FRAMES]]]]]
#   TIMING: lt (default) or at; RESOLUTIONS: "1280x1024 2048x1536" (default) or a subset;
#   FRAMES: A..B, the walkthroughs' frames (default: all 8). In the environment, SCENES: a
#   subset of the scenes (default: all five); ALGORITHMS: a subset of "bf db h hdb";
#   SETTINGS: more key=value settings, space-separated ("dram.scheduler=fcfs").
set -eu
build=${1:-build}
out=${2:-out/table1}
timing=${3:-lt}
resolutions=${4:-1280x1024 2048x1536}
frames=${5:-}
scenes=${SCENES:-simple knights amphitheater powerplant sponza}
algorithms=${ALGORITHMS:-bf db h hdb}
settings=""
for s in ${SETTINGS:-}; do settings="$settings --set $s"; done
for resolution in $resolutions; do
  for scene in $scenes; do
    for algorithm in $algorithms; do
      dir="$out/$scene-$resolution/$algorithm"
      mkdir -p "$dir"
      "$build/hsvsim" run --scene "$scene" --resolution "$resolution" \
        --algorithm "$algorithm" --no-images --quiet --set "pipeline.timing=$timing" $settings \
        ${frames:+--frames "$frames"} --out "$dir" > /dev/null 2> "$dir.log" ||
        { cat "$dir.log" >&2; exit 1; }
    done
  done
done
