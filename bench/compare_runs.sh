#!/bin/sh
# Compares two trees of run directories (as bench/table1_results.sh writes them) for
# bit-identical results: every stats.json without wall times, descriptions and the stamp of
# the hsvsim that made it, and every report.csv byte for byte. Keys only the second tree has
# (outputs added since) are listed, not counted as differences; anything the first has that
# the second lacks or changed is.
# Usage: bench/compare_runs.sh DIR_A DIR_B
set -eu
a=$1
b=$2
found=0
status=0
for stats in $(cd "$a" && find . -name stats.json | sort); do
  found=$((found + 1))
  dir=$(dirname "$stats")
  if [ ! -f "$b/$stats" ]; then
    echo "missing in $b: $stats"
    status=1
    continue
  fi
  python3 - "$a/$stats" "$b/$stats" <<'PY' || status=1
import json, sys

def drop(v):
    if isinstance(v, dict):
        return {k: drop(x) for k, x in v.items()
                if "wall" not in k and k not in ("description", "hsvsim")}
    if isinstance(v, list):
        return [drop(x) for x in v]
    return v

added = []

def same(x, y, path):
    if isinstance(x, dict) and isinstance(y, dict):
        added.extend(path + "/" + k for k in y if k not in x)
        return all(k in y and same(x[k], y[k], path + "/" + k) for k in x)
    if isinstance(x, list) and isinstance(y, list):
        return len(x) == len(y) and all(same(p, q, path) for p, q in zip(x, y))
    if x != y:
        print("differs: %s %s: %r vs %r" % (sys.argv[1], path, x, y))
    return x == y

ok = same(drop(json.load(open(sys.argv[1]))), drop(json.load(open(sys.argv[2]))), "")
for key in sorted(set(k.split("/", 2)[-1] if k.count("/") > 1 else k for k in added))[:5]:
    print("added in %s: %s" % (sys.argv[2], key))
sys.exit(0 if ok else 1)
PY
  cmp -s "$a/$dir/report.csv" "$b/$dir/report.csv" || { echo "differs: $dir/report.csv"; status=1; }
done
[ "$found" -gt 0 ] || { echo "no stats.json under $a"; exit 1; }
[ "$status" -eq 0 ] && echo "identical: $found runs"
exit "$status"
