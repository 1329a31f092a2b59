#!/bin/sh
# What `run --bottleneck` costs (docs/performance.md, "Bottleneck study"): the wall time of
# a run alone and with the study at -j 1 and -j 2, the median of RUNS runs each, with the
# ratio to the run alone.
# Usage: bench/bottleneck_cost.sh [BUILD_DIR] [RUNS] from the repository root after a Release
# build, the machine otherwise idle.
set -eu
build=${1:-build}
runs=${2:-3}
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

. "$(dirname "$0")/median_seconds.sh"

run="$build/hsvsim run --scene knights --frames 0 --algorithm h --no-images --quiet --out $scratch/out"
alone=$(median_seconds $run)
echo "| knights frame 0, H, loosely timed | wall time (s) | ratio to the run alone |"
echo "|---|---:|---:|"
awk -v a="$alone" 'BEGIN {printf "| the run alone | %.2f | 1.00 |\n", a}'
for j in 1 2; do
  t=$(median_seconds $run --bottleneck -j $j)
  awk -v j="$j" -v t="$t" -v a="$alone" 'BEGIN {
    printf "| with --bottleneck -j %s | %.2f | %.2f |\n", j, t, t / a}'
done
