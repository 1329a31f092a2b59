#!/bin/sh
# Regenerates the coverage baseline of the CI's regression slice
# (tests/data/verify/coverage_baseline.json, docs/verification.md "Closure"): the functional
# coverage of `hsvsim verify --seeds 1..300` with the default weights. Run it after a change
# that adds bins or makes the slice reach bins it did not; review the diff before committing.
set -eu
cd "$(dirname "$0")/.."
hsvsim=${HSVSIM:-build/hsvsim}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$hsvsim" verify --seeds 1..300 -j 2 --no-shrink --out "$out/verify" \
  --coverage tests/data/verify/coverage_baseline.json
