#!/usr/bin/env bash
# The RTL regression (docs/rtl.md, "Running a scene and a regression on RTL"): FRAMES
# (default 0) of every built-in scene at RESOLUTION through H and H+DB with every RTL block
# on, each bit-exact against golden, then `verify --seeds SEEDS` with every RTL block on. Run
# by CTest (tests/CMakeLists.txt) from the README's test command at 320x256, seeds 1..100;
# `scripts/rtl_regression.sh build 1..1000 scene 0..1` runs frames 0 and 1 of the scenes at
# their own resolution.
# Usage: scripts/rtl_regression.sh [BUILD_DIR] [SEEDS] [RESOLUTION|scene] [FRAMES]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
seeds="${2:-1..100}"
frames="${4:-0}"
resolution=()
if [ "${3:-320x256}" != scene ]; then resolution=(--resolution "${3:-320x256}"); fi
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1

failed=0
for scene_file in stimuli/scenes/*.json; do
  scene="$(basename "$scene_file" .json)"
  if ! "$build/hsvsim" run --scene "$scene" --frames "$frames" "${resolution[@]}" --algorithm h,hdb \
    --no-images --out "$scratch/$scene" --set rtl.all=true >"$scratch/$scene.txt" 2>"$scratch/$scene.err"; then
    echo "rtl_regression: $scene: the run failed:" >&2
    cat "$scratch/$scene.err" >&2
    failed=1
    continue
  fi
  exact="$(grep -c "bit-exact vs golden" "$scratch/$scene.txt" || true)"
  if [ "$exact" != 2 ]; then
    echo "rtl_regression: $scene: $exact of 2 algorithms bit-exact:" >&2
    grep -E "^(H|H\+DB) " "$scratch/$scene.txt" >&2 || true
    failed=1
  else
    echo "rtl_regression: $scene frames $frames: H and H+DB bit-exact with every RTL block"
  fi
done
"$build/hsvsim" verify --seeds "$seeds" --set rtl.all=true --out "$scratch/verify" -j "$(nproc)" ||
  failed=1
exit "$failed"
