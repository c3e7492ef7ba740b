#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Makes the pictures of docs/drift.md (paper Fig. 20-25 and a run on a real wind field) with the
# ghpf CLI and scripts/plot_drift_profile.py. Run from anywhere after building build/release:
#   bash scripts/drift_figures.sh
# Writes docs/img/drift/*.png and the summaries and profiles to out/drift/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

GHPF=${GHPF:-build/release/apps/ghpf}
PY=${PYTHON:-/usr/bin/python3}
IMG=docs/img/drift
OUT=out/drift
WIND=../shared/data/drift/ncar_uv300_wind/uv300.nc
mkdir -p "$IMG" "$OUT"

# plan NAME MAP ARGS...: picture, profile and JSON summary of one drift plan.
plan() {
  local name=$1 map=$2
  shift 2
  "$GHPF" plan --map "$map" --png "$IMG/$name.png" --png-size 360 --contours 12 \
    --drift-profile "$OUT/$name.csv" --json "$@" >"$OUT/$name.json"
}
profile() {  # profile NAME TITLE: the heading-drift differential of a plan
  "$PY" scripts/plot_drift_profile.py "$OUT/$1.csv" "$IMG/$1_differential.png" --title "$2"
}

# Fig. 20: a ccw vortex, the box empty and with an obstruction.
plan fig20_vortex maps/drift/box.pgm --start 10,10 --goal 90,90 --drift vortex:ccw
plan fig20_vortex_obstruction maps/drift/box_obstruction.pgm --start 10,10 --goal 90,90 \
  --drift vortex:ccw
profile fig20_vortex "Fig. 20: ccw vortex"
# Fig. 21-23: random correlated drift; 23 is the navigation policy of the same plan.
plan fig21_random maps/drift/box.pgm --start 10,10 --goal 90,90 --drift random:21
profile fig21_random "Fig. 22: random drift (Fig. 21)"
plan fig23_policy maps/drift/box.pgm --start 10,10 --goal 90,90 --drift random:21 --policy-arrows
# Fig. 24-25: another random drift, an obstacle in the middle.
plan fig24_random_obstacle maps/drift/box_bar.pgm --start 10,10 --goal 90,90 --drift random:24
profile fig24_random_obstacle "Fig. 25: random drift, obstacle (Fig. 24)"
# Real wind: January 300 hPa, New York -> London at an airliner's 230 m/s, on 47 km cells.
plan wind_nyc_london maps/drift/north_atlantic.pgm --resolution 47000 \
  --start 470000,2296044 --goal 6258833,3493980 --drift "$WIND" --drift-region -80,20,10,70 \
  --vehicle-speed 230 --drift-out "$OUT/wind.npy"
profile wind_nyc_london "New York -> London, January 300 hPa wind"
plan wind_london_nyc maps/drift/north_atlantic.pgm --resolution 47000 \
  --start 6258833,3493980 --goal 470000,2296044 --drift "$WIND" --drift-region -80,20,10,70 \
  --vehicle-speed 230
echo "drift figures: $(ls "$IMG" | wc -l) pictures in $IMG, summaries in $OUT" >&2
