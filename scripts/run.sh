#!/usr/bin/env bash
# Sets up, builds and runs the main job on the built-in default stream: the README's
# first command. Extra arguments go to hsvsim.
set -euo pipefail
cd "$(dirname "$0")/.."
# Only the packages of building and running hsvsim; scripts/test.sh installs the rest.
scripts/install-deps.sh run
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DHSVSIM_BUILD_TESTS=OFF -DHSVSIM_BUILD_BENCH=OFF
# Only what the main job needs; scripts/test.sh builds the tests and benchmarks too.
cmake --build build -j"$(nproc)" --target hsvsim
exec build/hsvsim "$@"
