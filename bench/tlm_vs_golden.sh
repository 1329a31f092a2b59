#!/bin/sh
# TLM model against golden model, wall time per algorithm (docs/performance.md).
# Usage: bench/tlm_vs_golden.sh [BUILD_DIR]
set -eu
build=${1:-build}
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
for alg in h bf hdb db; do
  "$build/bench/pipeline_bench" knights "$alg"
done
for alg in h bf; do
  "$build/bench/pipeline_bench" powerplant "$alg" 0 0
done
