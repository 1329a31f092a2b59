#!/bin/sh
# A sweep with -j 1 and with -j 2 (docs/performance.md): the wall time of each beside the sum
# of its points' own times (point.json "seconds"), which shows the driver's cost.
# Usage: bench/sweep_speed.sh [SPEC [REPETITIONS]] from the repository root after a Release
# build; SPEC defaults to sweeps/psv-cache-size.json, REPETITIONS to 3, and HSVSIM to
# build/hsvsim.
spec=${1:-sweeps/psv-cache-size.json}
reps=${2:-3}
hsvsim=${HSVSIM:-build/hsvsim}
out=${TMPDIR:-/tmp}/hsvsim-sweep-speed
for rep in $(seq 1 "$reps"); do
  for j in 1 2; do
    rm -rf "$out-$j"
    s=$(date +%s.%N)
    "$hsvsim" sweep "$spec" -j $j --out "$out-$j" > /dev/null 2>&1
    e=$(date +%s.%N)
    points=$(python3 -c "import json,glob;print(sum(json.load(open(f))['seconds'] for f in glob.glob('$out-$j/points/*/point.json')))")
    echo "rep $rep -j $j wall $(python3 -c "print($e - $s)") points_sum $points"
  done
done
