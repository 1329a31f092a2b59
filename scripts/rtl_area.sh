#!/usr/bin/env bash
# Synthesizes each RTL block under rtl/ with Yosys's generic `synth` and prints a Markdown
# table of its cells and flip-flops, per block and per parameter value (docs/rtl.md,
# "Area"): the PSV pool for 2 to 16 buffers and 4 to 16 hold entries, the delay-stream
# controller for vertex histories of 8 to 256 entries (about 3 minutes). Usage:
# scripts/rtl_area.sh [OUT.md]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-/dev/stdout}"
command -v yosys >/dev/null || { echo "rtl_area.sh: yosys not found (scripts/install-deps.sh)" >&2; exit 2; }

# synth TOP "CHPARAM..." FILE...: prints "cells flip-flops" of the flattened design.
synth() {
  local top="$1" params="$2"
  shift 2
  local stat
  stat="$(mktemp)"
  yosys -q -p "read_verilog -sv -DSYNTHESIS $*; ${params:+chparam $params $top;} \
    synth -flatten -top $top; tee -q -o $stat stat" >/dev/null
  awk '/Number of cells/ {c = $4} /\$_(DFF|DFFE|SDFF|SDFFE|SDFFCE|ALDFF|DLATCH)[A-Z0-9_]*_ / {f += $2}
       END {print c, f + 0}' "$stat"
  rm -f "$stat"
}

{
  echo "| block | parameters | cells | flip-flops |"
  echo "|---|---|---:|---:|"
  for buffers in 2 4 8 16; do
    read -r cells ffs < <(synth psv_pool "-set BUFFERS $buffers" rtl/psv_hold_table.sv rtl/psv_pool.sv)
    echo "| psv_pool | BUFFERS=$buffers, HOLD_ENTRIES=8 | $cells | $ffs |"
  done
  for entries in 4 16; do
    read -r cells ffs < <(synth psv_pool "-set HOLD_ENTRIES $entries" rtl/psv_hold_table.sv \
      rtl/psv_pool.sv)
    echo "| psv_pool | BUFFERS=16, HOLD_ENTRIES=$entries | $cells | $ffs |"
  done
  read -r cells ffs < <(synth stage2_decide "" rtl/stage2_decide.sv)
  echo "| stage2_decide | - | $cells | $ffs |"
  for history in 8 16 64 256; do
    read -r cells ffs < <(synth delay_stream "-set HISTORY $history" rtl/vertex_history.sv \
      rtl/delay_stream_writer.sv rtl/delay_stream_reader.sv rtl/delay_stream.sv)
    echo "| delay_stream | HISTORY=$history | $cells | $ffs |"
  done
} >"$out"
