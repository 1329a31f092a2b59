#!/usr/bin/env bash
# The installed hsvsim on its own (docs/cli.md, "Installing"): installs the build into a
# temporary prefix, moves the build tree out of the way, and from a directory outside the
# checkout runs a scene under a named configuration, a sweep of an installed spec and a
# verify from the installed files (the sweep's spec names an installed scene); a copy of the binary without its data is refused with the
# variable to set, and runs with HSVSIM_DATA. Then builds the Debian package and checks that
# it holds the binary and the data. The build tree is put back however the check ends.
# Usage: scripts/install_check.sh [BUILD_DIR] (default build), from the repository root.
set -euo pipefail
build=$(realpath "${1:-build}")
scratch=$(mktemp -d)
prefix="$scratch/prefix"
away="$build.away-$$"
restore() {
  if [ -d "$away" ]; then mv "$away" "$build"; fi
  rm -rf "$scratch"
}
trap restore EXIT
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1

cmake --install "$build" --prefix "$prefix" >/dev/null
mv "$build" "$away"
cd "$scratch"
hsvsim="$prefix/bin/hsvsim"

"$hsvsim" --version
"$hsvsim" run --scene simple --frames 0 --resolution 160x128 --config paper-2004 --algorithm h \
  --no-images --quiet --out run >/dev/null
grep -q '"bit_exact": true' run/stats.json
cat >spec.json <<'SPEC'
{"scenes": [{"scene": "knights", "frames": "0", "resolution": "64x48"}], "algorithms": ["h"],
 "axes": [{"key": "cache.psv.size_bytes", "values": [1024, 2048]}]}
SPEC
"$hsvsim" sweep spec.json -j 2 --out sweep >/dev/null 2>&1
test "$(grep -c ',done,' sweep/results.csv)" -eq 2
"$hsvsim" verify --seeds 1..4 -j 2 --out verify >/dev/null
"$hsvsim" config --list >/dev/null

# Without its data, a copy of the binary says where it looked and what to set.
mkdir -p lone/bin
cp "$hsvsim" lone/bin/hsvsim
if lone/bin/hsvsim run --scene simple --frames 0 --out lone/run 2>lone/err >/dev/null; then
  echo "install_check: a binary without its data ran" >&2
  exit 1
fi
grep -q "set HSVSIM_DATA" lone/err
HSVSIM_DATA="$prefix/share/hsvsim" lone/bin/hsvsim run --scene simple --frames 0 \
  --resolution 64x48 --algorithm h --no-images --quiet --out lone/run >/dev/null

mv "$away" "$build"
(cd "$build" && cpack -G DEB -B "$scratch/package" >/dev/null)
deb=$(ls "$scratch"/package/hsvsim_*.deb)
contents=$(dpkg-deb -c "$deb")
for path in ./usr/bin/hsvsim ./usr/share/hsvsim/configs/paper-2004.json \
  ./usr/share/hsvsim/scenes/knights.json ./usr/share/hsvsim/sweeps/table1.json \
  ./usr/share/hsvsim/waves/hsvsim.gtkw ./usr/share/doc/hsvsim/LICENSE; do
  grep -q " $path\$" <<<"$contents" || { echo "install_check: $deb lacks $path" >&2; exit 1; }
done
dpkg-deb -f "$deb" Depends | grep -q libsystemc
echo "install_check: the installed hsvsim ran a scene, a sweep and a verify; $(basename "$deb") holds it"
