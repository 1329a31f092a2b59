#!/bin/sh
# What the RTL blocks cost (docs/performance.md, "RTL in the loop"): wall time of a whole
# run of knights frame 0 with H, and of `verify` seeds per second, with every RTL block on
# (rtl.all=true) against the TLM units, in both timing modes, and with the blocks' coverage
# builds (--rtl-coverage); the median of RUNS runs each.
# Usage: bench/rtl_cost.sh [BUILD_DIR] [RUNS]
set -eu
build=${1:-build}
runs=${2:-3}
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

. "$(dirname "$0")/median_seconds.sh"

echo "| run | timing | TLM units (s) | every RTL block (s) | ratio | with --rtl-coverage (s) | ratio to RTL |"
echo "|---|---|---:|---:|---:|---:|---:|"
for mode in lt at; do
  run="$build/hsvsim run --scene knights --frames 0 --algorithm h --no-images --out $scratch/out"
  tlm=$(median_seconds $run --set pipeline.timing=$mode)
  rtl=$(median_seconds $run --set pipeline.timing=$mode --set rtl.all=true)
  cov=$(median_seconds $run --set pipeline.timing=$mode --set rtl.all=true \
    --rtl-coverage "$scratch/rtl.dat")
  awk -v m="$mode" -v t="$tlm" -v r="$rtl" -v c="$cov" 'BEGIN {
    printf "| knights frame 0, H | %s | %s | %s | %.2f | %s | %.2f |\n", m, t, r, r / t, c, c / r}'
done
verify="$build/hsvsim verify --seeds 1..200 --out $scratch/verify"
tlm=$(median_seconds $verify)
rtl=$(median_seconds $verify --set rtl.all=true)
cov=$(median_seconds $verify --set rtl.all=true --rtl-coverage "$scratch/rtl.dat")
awk -v t="$tlm" -v r="$rtl" -v c="$cov" 'BEGIN {
  printf "| verify --seeds 1..200 (-j 1) | drawn | %s (%.0f seeds/s) | %s (%.0f seeds/s) | %.2f | %s (%.0f seeds/s) | %.2f |\n",
         t, 200 / t, r, 200 / r, r / t, c, 200 / c, c / r}'
