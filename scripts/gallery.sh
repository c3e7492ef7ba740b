#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Regenerates the pictures of docs/gallery.md (docs/img/gallery/*.png) from the paper's figures'
# recipes, with the ghpf tool only. Deterministic: seeded noise, fixed starts and goals.
#
#   bash scripts/gallery.sh            # uses build/release/apps/ghpf (GHPF=... to override)
#
# Needs ../shared/data/terrain beside the checkout for Fig. 10-12 (the Jacksboro map ships in
# maps/, so only the DEM comparison needs it). Prints each command as it runs it.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ghpf=${GHPF:-$root/build/release/apps/ghpf}
out=$root/docs/img/gallery
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
[ -x "$ghpf" ] || { echo "gallery: build ghpf first ($ghpf not found)" >&2; exit 1; }

run() {
  echo "+ ghpf ${*//$work\//}" | sed "s|$root/||g"
  "$ghpf" "$@"
}
px=480

# ---- Fig. 7: the four HPF settings (docs/settings.md makes and shows them) ------------------
if [ -x "$root/scripts/make_setting_pictures.sh" ] && "$ghpf" plan --help | grep -q -- "--setting"; then
  echo "+ bash scripts/make_setting_pictures.sh  (docs/img/setting_*.png)"
  bash "$root/scripts/make_setting_pictures.sh" "$ghpf" "$root/docs/img" > /dev/null
else
  echo "gallery: this checkout has no 'plan --setting' yet; Fig. 7 skipped" >&2
fi

# ---- Fig. 8-9: a binary (deterministic) map, and GHPF's policy on it ---------------------------
# Smooth random blobs: seeded white noise, blurred, quantised at 0.49.
run map noise --size 64,48 --seed 8 --out "$work/n8.npy"
run map blur --map "$work/n8.npy" --sigma 3 --out "$work/b8.npy"
run map quantise --map "$work/b8.npy" --threshold 0.49 --out "$work/q8.npy"
run map show --map "$work/q8.npy" --png "$out/fig08_binary.png" --png-size $px
# Fig. 9: with --floor the field and the policy exist inside the P = 0 blobs too.
run plan --map "$work/q8.npy" --start-cell 8,44 --goal-cell 58,3 --floor 1e-4 \
  --png "$out/fig09_policy_floor.png" --png-size $px --quiet
# The deterministic case for comparison: no field inside the blobs (u = 0 there).
run plan --map "$work/q8.npy" --start-cell 8,44 --goal-cell 58,3 \
  --png "$out/fig09_policy_nofloor.png" --png-size $px --quiet

# ---- Fig. 10-12: a non-divisible environment (terrain), its path and its policy ---------------
jb=$root/maps/jacksboro/jacksboro.yaml
run map show --map "$jb" --png "$out/fig10_terrain.png" --png-size $px
run plan --map "$jb" --start 4500,23500 --goal 27700,2600 --path "$work/jb.json" \
  --png "$out/fig12_policy.png" --png-size $px --quiet
run map show --map "$jb" --path "$work/jb.json" --png "$out/fig11_path.png" --png-size $px

# ---- Fig. 13: another non-divisible environment, three start/goal pairs -----------------------
run map noise --size 96,72 --seed 13 --out "$work/n13.npy"
run map blur --map "$work/n13.npy" --sigma 3 --out "$work/b13.npy"
run map quantise --map "$work/b13.npy" --threshold 0.5 --out "$work/q13.npy"
run map blur --map "$work/q13.npy" --sigma 2 --out "$work/e13.npy"
run plan --map "$work/e13.npy" --start-cell 2,2 --goal-cell 93,69 --path "$work/p13a.json" --quiet
run plan --map "$work/e13.npy" --start-cell 2,69 --goal-cell 93,2 --path "$work/p13b.json" --quiet
run plan --map "$work/e13.npy" --start-cell 1,36 --goal-cell 94,36 --path "$work/p13c.json" --quiet
run map show --map "$work/e13.npy" --path "$work/p13a.json" --path "$work/p13b.json" \
  --path "$work/p13c.json" --png "$out/fig13_paths.png" --png-size $px

# ---- Fig. 17-19: white noise, a path through it, and the path over the risk levels -----------
run map noise --size 100,75 --seed 17 --low 0.05 --high 1 --out "$work/n17.npy"
run map show --map "$work/n17.npy" --png "$out/fig17_noise.png" --png-size $px
run plan --map "$work/n17.npy" --start-cell 3,3 --goal-cell 96,71 --path "$work/p17.json" --quiet
run map show --map "$work/n17.npy" --path "$work/p17.json" --png "$out/fig18_path.png" --png-size $px
run map risk --map "$work/n17.npy" --path "$work/p17.json" --levels 0.95 \
  --png "$out/fig19_risk95.png" --png-size $px
run map risk --map "$work/n17.npy" --path "$work/p17.json" --levels 0.85 \
  --png "$out/fig19_risk85.png" --png-size $px
# The same levels under 1 - P, and the straight line between the ends as a blind baseline.
run map risk --map "$work/n17.npy" --path "$work/p17.json" --levels 0.85,0.95 --measure complement \
  --png "$out/fig19_complement.png" --png-size $px
printf 'x,y\n3.5,3.5\n96.5,71.5\n' > "$work/line17.csv"
run map risk --map "$work/n17.npy" --path "$work/line17.csv" --levels 0.85,0.95
run map risk --map "$work/n17.npy" --path "$work/line17.csv" --levels 0.85,0.95 --measure complement

# How much of a path lies in the risky cells, against their share of the area and against the
# straight line between the same ends, over 12 noise maps (seeds 1..12): docs/gallery.md.
echo "seed measure level area_share path_share line_share"
for seed in $(seq 1 12); do
  "$ghpf" map noise --size 100,75 --seed "$seed" --low 0.05 --high 1 --out "$work/s.npy" > /dev/null
  "$ghpf" plan --map "$work/s.npy" --start-cell 3,3 --goal-cell 96,71 --path "$work/s.json" --quiet
  for measure in inverse complement; do
    path_json=$("$ghpf" map risk --map "$work/s.npy" --path "$work/s.json" --levels 0.85,0.95 \
      --measure $measure --json)
    line_json=$("$ghpf" map risk --map "$work/s.npy" --path "$work/line17.csv" --levels 0.85,0.95 \
      --measure $measure --json)
    python3 -c 'import json, sys
a, b = json.loads(sys.argv[1]), json.loads(sys.argv[2])
for la, lb in zip(a["levels"], b["levels"]):
    print(sys.argv[3], sys.argv[4], la["fraction"], la["area_share"], la["path_share"], lb["path_share"])' \
      "$path_json" "$line_json" "$seed" "$measure"
  done
done | tee "$work/exposure.txt"
python3 - "$work/exposure.txt" <<'PY'
import sys, statistics as st
rows = [l.split() for l in open(sys.argv[1])]
for measure in ("inverse", "complement"):
    for level in ("0.85", "0.95"):
        r = [x for x in rows if x[1] == measure and x[2] == level]
        area, path, line = (st.mean(float(x[k]) for x in r) for k in (3, 4, 5))
        below = sum(float(x[4]) < float(x[3]) for x in r)
        print(f"{measure:10s} >= {level}: area {100*area:.2f}%  path {100*path:.2f}%  "
              f"straight line {100*line:.2f}%  (path below area on {below} of {len(r)} maps)")
PY

du -ch "$out"/*.png | tail -1
