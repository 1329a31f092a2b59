#!/usr/bin/env bash
# Builds the libFuzzer targets (clang with ASan + UBSan, build-fuzz/) and runs each for
# SECONDS (default 15) from a seed corpus of the shipped scenes, models and the bad-input
# regression files. Fails on any crash, sanitizer report, leak, input slower than 10 s or
# allocation above 1 GiB, and names the artifact that reproduces it (docs/fuzzing.md).
#   scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-15}
shift || true
targets=("$@")
if [ "${#targets[@]}" -eq 0 ]; then
  targets=(stream_reader_fuzz scene_fuzz config_fuzz gltf_fuzz sweep_spec_fuzz sweep_state_fuzz)
fi

scripts/install-deps.sh
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHSVSIM_SANITIZE=ON -DHSVSIM_FUZZ=ON -DHSVSIM_BUILD_TESTS=OFF -DHSVSIM_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}"

work=build-fuzz/run
rm -rf "$work"
seeds() {
  case "$1" in
    stream_reader_fuzz) echo tests/data/bad_input/*.hsvs fuzz/corpus/stream/* ;;
    scene_fuzz) echo stimuli/scenes/*.json tests/data/bad_input/scene_*.json ;;
    config_fuzz) echo fuzz/corpus/config/* tests/data/bad_input/config_*.json ;;
    sweep_spec_fuzz) echo sweeps/*.json fuzz/corpus/sweep_spec/* ;;
    sweep_state_fuzz) echo fuzz/corpus/sweep_state/* ;;
    gltf_fuzz) echo tests/data/bad_input/*.gltf tests/data/bad_input/*.glb \
      stimuli/scenes/models/Fox/Fox.glb stimuli/scenes/models/Box/Box.gltf ;;
  esac
}
max_len() {
  case "$1" in
    gltf_fuzz) echo 262144 ;;
    stream_reader_fuzz) echo 65536 ;;
    sweep_state_fuzz) echo 65536 ;;
    *) echo 16384 ;;
  esac
}

failed=()
for t in "${targets[@]}"; do
  mkdir -p "$work/$t/seeds" "$work/$t/corpus" "$work/$t/tmp"
  # shellcheck disable=SC2046
  cp $(seeds "$t") "$work/$t/seeds/"
  echo "fuzz: $t for ${seconds}s" >&2
  if ! TMPDIR="$PWD/$work/$t/tmp" ASAN_OPTIONS=detect_leaks=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build-fuzz/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -max_len="$(max_len "$t")" -artifact_prefix="$work/$t/" \
    -print_final_stats=1 "$work/$t/corpus" "$work/$t/seeds" >"$work/$t/log" 2>&1; then
    failed+=("$t")
    tail -n 40 "$work/$t/log" >&2
    echo "fuzz: $t FAILED; reproduce with build-fuzz/fuzz/$t $work/$t/<artifact>" >&2
  else
    grep -E "stat::number_of_executed_units|stat::new_units_added" "$work/$t/log" |
      sed "s/^/fuzz: $t: /" >&2
  fi
done
if [ "${#failed[@]}" -ne 0 ]; then
  echo "fuzz: ${#failed[@]} target(s) failed: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} passed, 0 failed"
