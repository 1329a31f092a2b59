#!/bin/sh
# The sweep driver's cost and -j 2 against -j 1 on sweeps/psv-cache-size.json (docs/performance.md):
# wall time of each sweep beside the sum of its points' own times (point.json "seconds").
# Usage: bench/sweep_speed.sh (from the repository root, after a Release build)
for rep in 1 2 3; do
  for j in 1 2; do
    rm -rf ${TMPDIR:-/tmp}/hsvsim-sweep-speed-$j
    s=$(date +%s.%N)
    build/testbench/hsvsim sweep sweeps/psv-cache-size.json -j $j --out ${TMPDIR:-/tmp}/hsvsim-sweep-speed-$j > /dev/null 2>&1
    e=$(date +%s.%N)
    points=$(python3 -c "import json,glob;print(sum(json.load(open(f))['seconds'] for f in glob.glob('${TMPDIR:-/tmp}/hsvsim-sweep-speed-$j/points/*/point.json')))")
    echo "rep $rep -j $j wall $(python3 -c "print($e - $s)") points_sum $points"
  done
done
