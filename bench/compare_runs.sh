#!/bin/sh
# Compares two trees of run directories (as bench/table1_results.sh or quick_compare
# writes them) for bit-identical results: every stats.json without its wall times and descriptions, and
# every report.csv. Prints the differences and exits 1 when there are any.
# Usage: bench/compare_runs.sh DIR_A DIR_B
set -eu
a=$1
b=$2
status=0
strip() {
  python3 -c 'import json,sys
def drop(v):
    if isinstance(v, dict):
        return {k: drop(x) for k, x in v.items() if "wall" not in k and k != "description"}
    if isinstance(v, list):
        return [drop(x) for x in v]
    return v
print(json.dumps(drop(json.load(open(sys.argv[1]))), indent=1, sort_keys=True))' "$1"
}
found=0
for stats in $(cd "$a" && find . -name stats.json | sort); do
  found=$((found + 1))
  dir=$(dirname "$stats")
  if [ ! -f "$b/$stats" ]; then
    echo "missing in $b: $stats"
    status=1
    continue
  fi
  if ! strip "$a/$stats" > /tmp/compare_runs_a.$$ || ! strip "$b/$stats" > /tmp/compare_runs_b.$$; then
    status=1
    continue
  fi
  diff -u /tmp/compare_runs_a.$$ /tmp/compare_runs_b.$$ > /dev/null ||
    { echo "differs: $stats"; diff /tmp/compare_runs_a.$$ /tmp/compare_runs_b.$$ | head -20; status=1; }
  cmp -s "$a/$dir/report.csv" "$b/$dir/report.csv" || { echo "differs: $dir/report.csv"; status=1; }
done
rm -f /tmp/compare_runs_a.$$ /tmp/compare_runs_b.$$
[ "$found" -gt 0 ] || { echo "no stats.json under $a"; exit 1; }
[ "$status" -eq 0 ] && echo "identical: $found runs"
exit "$status"
