#!/bin/sh
# What the RTL blocks cost (docs/performance.md, "RTL in the loop"): wall time of a whole
# run of knights frame 0 with H, and of `verify` seeds per second, with every RTL block on
# (rtl.all=true) against the TLM units, in both timing modes; the median of RUNS runs each.
# Usage: bench/rtl_cost.sh [BUILD_DIR] [RUNS]
set -eu
build=${1:-build}
runs=${2:-3}
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# median_seconds CMD...: the median wall time of RUNS runs of CMD, output discarded.
median_seconds() {
  i=0
  : >"$scratch/times"
  while [ "$i" -lt "$runs" ]; do
    start=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" 'BEGIN {print b - a}' >>"$scratch/times"
    i=$((i + 1))
  done
  sort -n "$scratch/times" | awk '{t[NR] = $1} END {printf "%.3f", t[int((NR + 1) / 2)]}'
}

echo "| run | timing | TLM units (s) | every RTL block (s) | ratio |"
echo "|---|---|---:|---:|---:|"
for mode in lt at; do
  tlm=$(median_seconds "$build/hsvsim" run --scene knights --frames 0 --algorithm h --no-images \
    --out "$scratch/out" --set pipeline.timing=$mode)
  rtl=$(median_seconds "$build/hsvsim" run --scene knights --frames 0 --algorithm h --no-images \
    --out "$scratch/out" --set pipeline.timing=$mode --set rtl.all=true)
  echo "| knights frame 0, H | $mode | $tlm | $rtl | $(awk -v r="$rtl" -v t="$tlm" 'BEGIN {printf "%.2f", r / t}') |"
done
tlm=$(median_seconds "$build/hsvsim" verify --seeds 1..200 --out "$scratch/verify")
rtl=$(median_seconds "$build/hsvsim" verify --seeds 1..200 --out "$scratch/verify" --set rtl.all=true)
awk -v r="$rtl" -v t="$tlm" 'BEGIN {
  printf "| verify --seeds 1..200 (-j 1) | drawn | %s (%.0f seeds/s) | %s (%.0f seeds/s) | %.2f |\n",
         t, 200 / t, r, 200 / r, r / t}'
