#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Writes the seed corpora of the dem and netcdf harnesses (tests/fuzz/corpus/{dem,netcdf}/):
# small valid inputs of each variant the readers take, so the fuzzers start inside the formats.
# Needs NumPy and libnetcdf (the NetCDF files are written through its C API with ctypes).
#   python3 tests/fuzz/make_seeds.py [SHARED_DATA]    (default ../shared/data)
import ctypes
import io
import json
import pathlib
import struct
import sys

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
SHARED = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else HERE.parents[2] / "shared" / "data")


def npy_bytes(array):
    out = io.BytesIO()
    np.save(out, array)
    return out.getvalue()


def resolution_byte(metres):
    """fuzz_dem.cpp: the output cell size is 2^((b - 128) / 4) metres."""
    return max(0, min(255, round(128 + 4 * np.log2(metres))))


def dem_input(flags, out_metres, doc, array):
    text = json.dumps(doc).encode() if doc is not None else b""
    return bytes([flags, resolution_byte(out_metres)]) + struct.pack("<H", len(text)) + text + \
        npy_bytes(array)


def write_dem_seeds(folder):
    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(14)
    z = rng.normal(300.0, 20.0, size=(5, 6))
    georef = {"xmin": -84.4, "xmax": -84.395, "ymin": 36.73, "ymax": 36.726, "dx": 0.000833,
              "dy": 0.000833, "shape_rows_cols": [5, 6], "dtype": "float64", "units": "m"}
    (folder / "georef_f8").write_bytes(dem_input(1, 100.0, georef, z))
    sidecar = {"schema": "ghpf.grid/1", "resolution": 0.5, "origin": [1.0, 2.0], "shape": [5, 6]}
    (folder / "sidecar_f8").write_bytes(dem_input(2, 1.0, sidecar, z))
    (folder / "resolution_f4").write_bytes(dem_input(4, 1.0, None, z.astype("<f4")))
    # The corner of the real Jacksboro DEM (int16, row 0 north) with its georeference.
    elevation = SHARED / "terrain" / "jacksboro_elevation_m.npy"
    if elevation.exists():
        crop = np.load(elevation)[:12, :10].astype("<i2")
        doc = json.loads((SHARED / "terrain" / "jacksboro_elevation_m.json").read_text())
        doc["shape_rows_cols"] = list(crop.shape)
        (folder / "jacksboro_corner_i2").write_bytes(dem_input(1, 150.0, doc, crop))


# ---- NetCDF through libnetcdf's C API ----------------------------------------------------------
NC = ctypes.CDLL("libnetcdf.so.19")
NC_CLOBBER, NC_64BIT_OFFSET, NC_64BIT_DATA, NC_NETCDF4, NC_CLASSIC_MODEL = (
    0x0000, 0x0200, 0x0020, 0x1000, 0x0100)
NC_SHORT, NC_FLOAT, NC_DOUBLE = 3, 5, 6


def check(status):
    if status != 0:
        raise RuntimeError(NC.nc_strerror(status).decode())


class Writer:
    def __init__(self, path, mode):
        self.id = ctypes.c_int()
        check(NC.nc_create(str(path).encode(), mode, ctypes.byref(self.id)))

    def dim(self, name, length):
        d = ctypes.c_int()
        check(NC.nc_def_dim(self.id, name.encode(), ctypes.c_size_t(length), ctypes.byref(d)))
        return d.value

    def var(self, name, nc_type, dims, **attributes):
        v = ctypes.c_int()
        ids = (ctypes.c_int * len(dims))(*dims)
        check(NC.nc_def_var(self.id, name.encode(), nc_type, len(dims), ids, ctypes.byref(v)))
        for key, value in attributes.items():
            if isinstance(value, str):
                check(NC.nc_put_att_text(self.id, v, key.encode(), ctypes.c_size_t(len(value)),
                                         value.encode()))
            else:
                x = ctypes.c_double(value)
                check(NC.nc_put_att_double(self.id, v, key.encode(), NC_DOUBLE if nc_type !=
                                           NC_FLOAT else NC_FLOAT, ctypes.c_size_t(1),
                                           ctypes.byref(x)))
        return v.value

    def deflate(self, var):
        check(NC.nc_def_var_deflate(self.id, var, 1, 1, 9))

    def end_define(self):
        check(NC.nc_enddef(self.id))

    def put(self, var, values):
        data = np.ascontiguousarray(values, dtype=np.float64)
        check(NC.nc_put_var_double(self.id, var, data.ctypes.data_as(ctypes.c_void_p)))

    def close(self):
        check(NC.nc_close(self.id))


def lonlat_file(path, mode, compress=False):
    """U/V on lon -20..20, lat 10..-10 (north first), two times, float with a _FillValue."""
    w = Writer(path, mode)
    t, y, x = w.dim("time", 2), w.dim("lat", 3), w.dim("lon", 4)
    vt = w.var("time", NC_DOUBLE, [t], units="hours since 2000-01-01")
    vy = w.var("lat", NC_DOUBLE, [y], units="degrees_north")
    vx = w.var("lon", NC_DOUBLE, [x], units="degrees_east")
    vu = w.var("U", NC_FLOAT, [t, y, x], units="m/s", _FillValue=-999.0)
    vv = w.var("V", NC_FLOAT, [t, y, x], units="m/s", _FillValue=-999.0)
    if compress:
        w.deflate(vu)
        w.deflate(vv)
    w.end_define()
    w.put(vt, [0, 6])
    w.put(vy, [10, 0, -10])
    w.put(vx, [-20, -7, 7, 20])
    w.put(vu, np.arange(24) / 4.0)
    w.put(vv, -np.arange(24) / 8.0)
    w.close()


def metres_file(path, mode):
    """uo/vo on x/y in km, short data with scale_factor and add_offset, speeds in knots."""
    w = Writer(path, mode)
    y, x = w.dim("y", 3), w.dim("x", 3)
    vy = w.var("y", NC_DOUBLE, [y], units="km")
    vx = w.var("x", NC_DOUBLE, [x], units="km")
    vu = w.var("uo", NC_SHORT, [y, x], units="knots", scale_factor=0.01, add_offset=0.0)
    vv = w.var("vo", NC_SHORT, [y, x], units="knots", scale_factor=0.01, add_offset=1.0)
    w.end_define()
    w.put(vy, [-1, 0, 1])
    w.put(vx, [-1, 0, 1])
    w.put(vu, np.arange(9) * 10)
    w.put(vv, -np.arange(9) * 10)
    w.close()


def standard_names_file(path, mode):
    """Components found by their standard_name, x/y in metres, cm/s, increasing axes."""
    w = Writer(path, mode)
    y, x = w.dim("y", 2), w.dim("x", 3)
    vy = w.var("y", NC_DOUBLE, [y], units="m")
    vx = w.var("x", NC_DOUBLE, [x], units="m")
    vu = w.var("east", NC_DOUBLE, [y, x], units="cm/s", standard_name="eastward_sea_water_velocity")
    vv = w.var("north", NC_DOUBLE, [y, x], units="cm/s",
               standard_name="northward_sea_water_velocity")
    w.end_define()
    w.put(vy, [-5, 5])
    w.put(vx, [-5, 0, 5])
    w.put(vu, [10, 20, 30, 40, 50, 60])
    w.put(vv, [1, 2, 3, 4, 5, 6])
    w.close()


def write_netcdf_seeds(folder):
    folder.mkdir(parents=True, exist_ok=True)
    made = {
        "classic_lonlat.nc": lambda p: lonlat_file(p, NC_CLOBBER),
        "offset64_metres.nc": lambda p: metres_file(p, NC_CLOBBER | NC_64BIT_OFFSET),
        "cdf5_standard_names.nc": lambda p: standard_names_file(p, NC_CLOBBER | NC_64BIT_DATA),
        "netcdf4_deflate_lonlat.nc": lambda p: lonlat_file(p, NC_CLOBBER | NC_NETCDF4, True),
        "netcdf4_classic_metres.nc":
            lambda p: metres_file(p, NC_CLOBBER | NC_NETCDF4 | NC_CLASSIC_MODEL),
    }
    for name, make in made.items():
        tmp = folder / (name + ".tmp")
        make(tmp)
        # fuzz_netcdf.cpp: byte 0 holds the options (time 0, no region, names found by search).
        (folder / name.removesuffix(".nc")).write_bytes(b"\0" + tmp.read_bytes())
        tmp.unlink()


if __name__ == "__main__":
    write_dem_seeds(HERE / "corpus" / "dem")
    write_netcdf_seeds(HERE / "corpus" / "netcdf")
