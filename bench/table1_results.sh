#!/bin/sh
# Reproduces the paper's Table 1 with the TLM model (docs/results.md): the five walkthroughs
# at 1280x1024 and at 2048x1536, all four algorithms, default configuration. Writes each
# run's report under OUT/<scene>-<resolution>/ and prints one combined CSV on stdout.
# Usage: bench/table1_results.sh [BUILD_DIR [OUT]]
set -eu
build=${1:-build}
out=${2:-out/table1}
mkdir -p "$out"
header=
for resolution in 1280x1024 2048x1536; do
  for scene in simple knights amphitheater powerplant sponza; do
    dir="$out/$scene-$resolution"
    "$build/testbench/hsvsim" run --scene "$scene" --resolution "$resolution" --no-images \
      --quiet --out "$dir" > /dev/null 2> "$dir.log" || { cat "$dir.log" >&2; exit 1; }
    if [ -z "$header" ]; then
      header=$(head -n 1 "$dir/report.csv")
      echo "scene,resolution,$header"
    fi
    tail -n +2 "$dir/report.csv" | sed "s/^/$scene,$resolution,/"
  done
done
