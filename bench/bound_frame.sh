#!/bin/sh
# The runs behind docs/dram.md ("Address mapping") and docs/hardware.md ("Timing"): the
# synthetic large-caster frames under the settings the docs compare.
# Usage: bench/bound_frame.sh [BUILD_DIR]
set -eu
b=${1:-build}/bench/bound_frame_bench
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
mshrs4="cache.z.mshrs=4 cache.stencil.mshrs=4 cache.z.write_buffer=4 cache.stencil.write_buffer=4"
for timing in '"lt"' '"at"'; do
  echo "== 1280x1024, 8 casters, $timing: whole-row interleave, 256-byte interleave"
  "$b" 1280 1024 8 "pipeline.timing=$timing" dram.channel_interleave_bytes=0
  "$b" 1280 1024 8 "pipeline.timing=$timing"
done
echo "== 1280x1024, 8 casters, at, whole-row interleave: 4 miss registers and write-buffer entries, 16 miss registers"
"$b" 1280 1024 8 'pipeline.timing="at"' dram.channel_interleave_bytes=0 $mshrs4
"$b" 1280 1024 8 'pipeline.timing="at"' dram.channel_interleave_bytes=0 cache.z.write_buffer=4 cache.stencil.write_buffer=4
echo "== 128x128, 40 casters, lt: plain set index, XOR set index"
"$b" 128 128 40 cache.z.xor_sets=false cache.stencil.xor_sets=false cache.psv.xor_sets=false
"$b" 128 128 40
