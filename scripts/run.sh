#!/usr/bin/env bash
# Sets up, builds and runs the main job on the built-in default stream: the README's
# first command. Extra arguments go to hsvsim.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
exec build/testbench/hsvsim "$@"
