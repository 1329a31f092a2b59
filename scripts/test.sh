#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite, then every fuzz target for 15 s: the
# README's test command.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHSVSIM_BUILD_TESTS=ON -DHSVSIM_BUILD_BENCH=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
# The installed hsvsim away from the build tree, and its Debian package (docs/cli.md).
scripts/install_check.sh build
# Every fuzz target briefly, on the sanitizer build (docs/fuzzing.md).
scripts/fuzz.sh 15
