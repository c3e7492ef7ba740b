#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Derive the graded demo map maps/jacksboro/ from the Jacksboro fault DEM.

The fitness of a cell for a ground vehicle falls with the terrain slope s (rise over run):

    P = exp(-(s / s0)^2)            for s <= s_max
    P = 0                           for s >  s_max (too steep: forbidden, the set Omega_o of eq. 1)

P is rounded to steps of 0.01 (the precision of a nav2 "scale" map) with 0.01 as the smallest
admissible value, and written as an 8-bit PGM (bright = fit, row 0 = north) with a nav2
map_server YAML in mode "scale", so P = 1 - occupancy / 100 reads back as the value written.

The DEM's 3 arc-second cells are not square (about 74.6 m x 92.5 m at 36.6 N); the elevation is
resampled bilinearly onto square cells of --resolution metres in a local frame: x east, y north,
origin (0, 0) at the south-west corner of the DEM. Standard library only (no NumPy).

    python3 scripts/make_terrain_map.py                       # rewrites maps/jacksboro/
    python3 scripts/make_terrain_map.py --dem ../shared/data/terrain/jacksboro_elevation_m.npy
"""

import argparse
import array
import ast
import json
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def read_npy_int16(path):
    """A C-order little-endian int16 .npy (format 1.x) as (rows, cols, flat array)."""
    with open(path, "rb") as f:
        if f.read(6) != b"\x93NUMPY":
            sys.exit(f"{path}: not a .npy file")
        major = f.read(2)[0]
        size = struct.unpack("<H" if major == 1 else "<I", f.read(2 if major == 1 else 4))[0]
        header = ast.literal_eval(f.read(size).decode("latin1"))
        if header["descr"] != "<i2" or header["fortran_order"] or len(header["shape"]) != 2:
            sys.exit(f"{path}: expected a C-order <i2 2D array, got {header}")
        rows, cols = header["shape"]
        data = array.array("h")
        data.frombytes(f.read(2 * rows * cols))
        if sys.byteorder != "little":
            data.byteswap()
    if len(data) != rows * cols:
        sys.exit(f"{path}: truncated")
    return rows, cols, data


def metres_per_degree(lat_deg):
    """WGS84 lengths of one degree of latitude and of longitude at lat_deg."""
    phi = math.radians(lat_deg)
    m_lat = 111132.954 - 559.822 * math.cos(2 * phi) + 1.175 * math.cos(4 * phi)
    m_lon = 111412.84 * math.cos(phi) - 93.5 * math.cos(3 * phi)
    return m_lat, m_lon


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dem", default=os.path.join(ROOT, "..", "shared", "data", "terrain",
                                                  "jacksboro_elevation_m.npy"))
    ap.add_argument("--out-dir", default=os.path.join(ROOT, "maps", "jacksboro"))
    ap.add_argument("--name", default="jacksboro")
    ap.add_argument("--resolution", type=float, default=90.0, help="cell side, metres")
    ap.add_argument("--s0", type=float, default=0.25, help="slope scale of the fitness")
    ap.add_argument("--s-max", type=float, default=0.5, help="steeper cells are forbidden")
    args = ap.parse_args()

    meta_path = os.path.splitext(args.dem)[0] + ".json"
    with open(meta_path) as f:
        meta = json.load(f)
    rows, cols, z = read_npy_int16(args.dem)
    if [rows, cols] != meta["shape_rows_cols"]:
        sys.exit(f"{args.dem}: shape {rows}x{cols} does not match {meta_path}")
    # matplotlib naming: "ymin" is the latitude of row 0, the NORTH edge.
    lat_n, lat_s = meta["ymin"], meta["ymax"]
    m_lat, m_lon = metres_per_degree(0.5 * (lat_n + lat_s))
    dx_src, dy_src = meta["dx"] * m_lon, meta["dy"] * m_lat  # metres per source cell
    width_m, height_m = cols * dx_src, rows * dy_src

    res = args.resolution
    nx, ny = int(width_m // res), int(height_m // res)

    def elevation(x, y):
        """Bilinear elevation at local metres (x east, y north from the SW corner)."""
        u = min(max(x / dx_src - 0.5, 0.0), cols - 1.0)  # source column coordinate
        v = min(max((height_m - y) / dy_src - 0.5, 0.0), rows - 1.0)  # source row (from north)
        c0, r0 = min(int(u), cols - 2), min(int(v), rows - 2)
        fu, fv = u - c0, v - r0
        k = r0 * cols + c0
        return ((1 - fu) * (1 - fv) * z[k] + fu * (1 - fv) * z[k + 1] +
                (1 - fu) * fv * z[k + cols] + fu * fv * z[k + cols + 1])

    # h[j][i], j = 0 the south row, at cell centres.
    h = [[elevation((i + 0.5) * res, (j + 0.5) * res) for i in range(nx)] for j in range(ny)]

    def slope(i, j):
        i0, i1 = max(i - 1, 0), min(i + 1, nx - 1)
        j0, j1 = max(j - 1, 0), min(j + 1, ny - 1)
        gx = (h[j][i1] - h[j][i0]) / ((i1 - i0) * res)
        gy = (h[j1][i] - h[j0][i]) / ((j1 - j0) * res)
        return math.hypot(gx, gy)

    fitness = [[0.0] * nx for _ in range(ny)]
    for j in range(ny):
        for i in range(nx):
            s = slope(i, j)
            if s <= args.s_max:
                fitness[j][i] = max(0.01, round(100 * math.exp(-(s / args.s0) ** 2)) / 100)

    os.makedirs(args.out_dir, exist_ok=True)
    pgm = os.path.join(args.out_dir, args.name + ".pgm")
    with open(pgm, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (nx, ny))
        for j in reversed(range(ny)):  # image row 0 = north
            f.write(bytes(round(255 * p) for p in fitness[j]))
    yaml = os.path.join(args.out_dir, args.name + ".yaml")
    with open(yaml, "w") as f:
        f.write(
            f"# Generated by scripts/make_terrain_map.py: P = exp(-(slope/{args.s0:g})^2), P = 0 where\n"
            f"# slope > {args.s_max:g}; local frame, origin = SW corner of the DEM "
            f"({-meta['xmin']:.6f} W, {lat_s:.6f} N), x east, y north.\n"
            f"image: {args.name}.pgm\n"
            f"mode: scale\n"
            f"resolution: {res:g}\n"
            f"origin: [0.0, 0.0, 0.0]\n"
            f"negate: 0\n"
            f"occupied_thresh: 1.0\n"
            f"free_thresh: 0.0\n")

    flat = [p for row in fitness for p in row]
    forbidden = sum(1 for p in flat if p == 0.0)
    print(f"{pgm}: {nx} x {ny} cells of {res:g} m ({nx * res:.0f} m x {ny * res:.0f} m), "
          f"forbidden {forbidden} ({100 * forbidden / len(flat):.1f}%), "
          f"mean P {sum(flat) / len(flat):.3f}")


if __name__ == "__main__":
    main()
