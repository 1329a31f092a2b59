#!/bin/sh
# Frame times of the RTL blocks against their TLM twins (docs/rtl.md, "Timing against the
# TLM twins"): frame 0 of each scene at 640x512, loosely timed, H and H+DB, with one RTL
# block on at a time and with all of them, as ratios to the TLM units' simulated frame time.
# Usage: bench/rtl_timing.sh [BUILD_DIR] [SCENE...]
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
scenes=${*:-knights amphitheater powerplant sponza}
export SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# frame_ms SCENE [SET...]: "H HDB" simulated frame times (ms) of frame 0.
frame_ms() {
  scene=$1
  shift
  "$build/hsvsim" run --scene "$scene" --frames 0 --resolution 640x512 --algorithm h,hdb \
    --no-images --quiet --out "$scratch/out" "$@" >/dev/null 2>&1
  awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "frame_ms") c = i}
           NR > 1 {t[$1] = $c} END {print t["h"], t["hdb"]}' "$scratch/out/report.csv"
}

blocks="psv_pool stage2_decide delay_stream all"
printf "| scene |"
for b in $blocks; do printf " \`rtl.%s\` |" "$b"; done
printf "\n|---|"
for b in $blocks; do printf -- "---:|"; done
printf "\n"
for scene in $scenes; do
  read -r th thdb <<EOT
$(frame_ms "$scene")
EOT
  printf "| %s |" "$scene"
  for b in $blocks; do
    read -r rh rhdb <<EOT
$(frame_ms "$scene" --set "rtl.$b=true")
EOT
    awk -v a="$rh" -v b="$th" -v c="$rhdb" -v d="$thdb" 'BEGIN {printf " %.3f / %.3f |", a / b, c / d}'
  done
  printf "\n"
done
