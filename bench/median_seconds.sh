# Sourced by the whole-run benchmarks (bench/rtl_cost.sh, bench/bottleneck_cost.sh).
# median_seconds CMD...: the median wall time in seconds (three decimals) of $runs runs of
# CMD, its output discarded; $scratch is a scratch directory of the caller's.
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
