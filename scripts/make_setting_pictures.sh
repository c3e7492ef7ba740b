#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The paper's Fig. 7: the navigation policy of the four HPF settings on one simple rectangular
# environment with two obstacles (docs/settings.md shows and explains the pictures).
#
#   bash scripts/make_setting_pictures.sh GHPF_EXE OUTDIR     # writes OUTDIR/setting_*.png
#
# The map is written here as a text PGM (P2): 48 x 32 cells of 1 m, white (P = 1) with a wall
# west of the goal and a block to the north-west of it (P = 0). Prints each command it runs.
set -euo pipefail

[ $# -eq 2 ] || { echo "usage: $0 GHPF_EXE OUTDIR" >&2; exit 2; }
ghpf=$1
out=$2
[ -x "$ghpf" ] || { echo "make_setting_pictures: '$ghpf' is not an executable" >&2; exit 1; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Rows from the north (image order); cell (i, j) with j counted from the south is row 31 - j.
awk 'BEGIN {
  nx = 48; ny = 32; print "P2"; print nx, ny; print 255;
  for (r = 0; r < ny; ++r) {
    j = ny - 1 - r; line = "";
    for (i = 0; i < nx; ++i) {
      p = 255;
      if (i >= 26 && i <= 28 && j >= 6 && j <= 22) p = 0;   # the wall west of the goal
      if (i >= 12 && i <= 19 && j >= 20 && j <= 26) p = 0;  # the block to the north-west
      line = line (i ? " " : "") p;
    }
    print line;
  }
}' > "$work/rect.pgm"

run() {
  echo "+ ghpf ${*//$work\//}"
  "$ghpf" "$@"
}
common=(--map "$work/rect.pgm" --goal 40.5,14.5 --png-size 320 --contours 12 --quiet)
run plan "${common[@]}" --setting neumann --start 4.5,14.5 --png "$out/setting_neumann.png"
run plan "${common[@]}" --setting neumann-inflow --png "$out/setting_neumann_inflow.png"
run plan "${common[@]}" --setting dirichlet --png "$out/setting_dirichlet.png"
run plan "${common[@]}" --setting biharmonic --png "$out/setting_biharmonic.png"
