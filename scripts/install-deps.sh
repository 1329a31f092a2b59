#!/usr/bin/env bash
# Installs the Debian packages hsvsim needs. `scripts/install-deps.sh run` installs only what
# building and running hsvsim needs (scripts/run.sh); with no argument, also what the test
# suite, the benchmarks, the plots, the cluster backend, the fuzzers, the RTL area and the
# package need (scripts/test.sh; file: cpack -G DEB reads the binaries' types with it).
# Idempotent: when every package is already installed it does nothing.
set -euo pipefail

run_packages=(
  build-essential cmake pkg-config
  libsystemc-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libcli11-dev libstb-dev
  verilator
)
all_packages=(
  clang-format clang libclang-rt-14-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev gtkwave
  python3-matplotlib
  slurmctld slurmd slurm-client munge
  yosys
  file
)

case "${1:-all}" in
  run) packages=("${run_packages[@]}") ;;
  all) packages=("${run_packages[@]}" "${all_packages[@]}") ;;
  *)
    echo "usage: scripts/install-deps.sh [run|all]" >&2
    exit 2
    ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
