#!/bin/sh
# The approximately-timed mode against the loosely-timed one (and both against golden),
# wall time on frame 0 of knights and powerplant for BF and H (docs/performance.md).
# Usage: bench/timing_modes.sh [BUILD_DIR]
set -eu
build=${1:-build}
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
for scene in knights powerplant; do
  for alg in bf h; do
    for mode in lt at; do
      "$build/bench/pipeline_bench" "$scene" "$alg" 0 0 "$mode"
    done
  done
done
