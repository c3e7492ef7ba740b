#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""End-to-end tests of `mpirun -np K ghpf plan` against the single-process solve.

Usage: distributed_plan.py GHPF MPIRUN WORKDIR CASE

Each case writes its maps (pure Python: no NumPy needed), runs the single-process plan, then
the distributed plan on 1..4 ranks (GHPF_DISTRIBUTED=1 makes one rank take the distributed
pipeline too), and compares V (max |dV| <= 1e-7, the solves stop at a relative residual of
1e-10) and the path (every vertex within 0.1 cell of the other polyline). The failure cases
check that every rank exits with the same code and stderr holds exactly one line.
"""
import json
import math
import os
import shutil
import struct
import subprocess
import sys

GHPF, MPIRUN, WORK, CASE = sys.argv[1:5]
RANKS = (1, 2, 3, 4)
V_TOL = 1e-7
PATH_TOL_CELLS = 0.1


def write_npy(path, rows, shape):
    """float64 C-order .npy of a flat list."""
    header = "{'descr': '<f8', 'fortran_order': False, 'shape': (%s), }" % (
        ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else ""))
    pad = 64 - (10 + len(header) + 1) % 64
    header += " " * (pad % 64) + "\n"
    with open(path, "wb") as f:
        f.write(b"\x93NUMPY\x01\x00" + struct.pack("<H", len(header)) + header.encode())
        f.write(struct.pack("<%dd" % len(rows), *rows))


def write_pgm(path, rows, shape, maxval=255):
    """Binary PGM of a flat field list (row 0 south): image row 0 is the top (field row ny-1)."""
    ny, nx = shape
    out = bytearray(b"P5\n# distributed test\n%d %d\n%d\n" % (nx, ny, maxval))
    for r in range(ny):
        j = ny - 1 - r
        for i in range(nx):
            v = int(round(rows[j * nx + i] * maxval))
            out += bytes([v >> 8, v & 0xff]) if maxval > 255 else bytes([v])
    with open(path, "wb") as f:
        f.write(out)


def read_npy(path):
    with open(path, "rb") as f:
        data = f.read()
    assert data[:6] == b"\x93NUMPY", path
    n = struct.unpack("<H", data[8:10])[0]
    body = data[10 + n:]
    return list(struct.unpack("<%dd" % (len(body) // 8), body))


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(args, ranks=None, env_extra=None):
    env = dict(os.environ)
    env.update(env_extra or {})
    if ranks is None:
        cmd = [GHPF] + args
    else:
        env["GHPF_DISTRIBUTED"] = "1"
        # Each rank records its own exit code; mpirun's own is then 0 unless a rank hung/died.
        wrapper = 'rc=0; "$@" || rc=$?; echo $rc > "rc.${OMPI_COMM_WORLD_RANK:-0}"'
        cmd = [MPIRUN, "--oversubscribe", "-np", str(ranks), "sh", "-c", wrapper, "sh",
               GHPF] + args
        for k in range(ranks):
            if os.path.exists("rc.%d" % k):
                os.remove("rc.%d" % k)
    p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=50)
    codes = None
    if ranks is not None:
        codes = []
        for k in range(ranks):
            with open("rc.%d" % k) as f:
                codes.append(int(f.read()))
    return p, codes


def polyline_distance(points, line):
    """Largest distance from a vertex of `points` to the polyline `line`."""
    worst = 0.0
    for p in points:
        best = math.inf
        for a, b in zip(line, line[1:]):
            ab = [y - x for x, y in zip(a, b)]
            ap = [y - x for x, y in zip(a, p)]
            den = sum(c * c for c in ab)
            t = 0.0 if den == 0 else max(0.0, min(1.0, sum(x * y for x, y in zip(ap, ab)) / den))
            q = [x + t * c for x, c in zip(a, ab)]
            best = min(best, math.dist(p, q))
        worst = max(worst, best)
    return worst


def path_points(file):
    with open(file) as f:
        doc = json.load(f)
    return [[pose["pose"]["position"][k] for k in ("x", "y", "z")] for pose in doc["poses"]]


def owner_of(summary, row):
    """The rank whose band holds the row coordinate `row` (cells)."""
    for r in summary["per_rank"]:
        if r["first_row"] <= math.floor(row) < r["first_row"] + r["rows"]:
            return r["rank"]
    fail("row %g is in no band" % row)


def memory_check():
    """Rank 0 holds its band only: on 2 ranks of a 1024^2 map its peak memory is within half
    the old whole-grid gather (9 bytes a cell: V and the roles, 9 MiB) of rank 1's."""
    n = 1024
    write_npy("uniform.npy", [1.0] * (n * n), (n, n))
    p, codes = run(["plan", "--map", "uniform.npy", "--start", "10.5,10.5", "--goal",
                    "1000.5,1000.5", "--solver", "hypre-boomeramg", "--json", "--path",
                    "uniform_p.json"], 2)
    if codes != [0, 0] or p.returncode != 0:
        fail("memory: exit codes %s: %s" % (codes, p.stderr))
    summary = json.loads(p.stdout)
    if not summary["reached_goal"] or summary["handoffs"] < 1:
        fail("memory: the path did not cross the bands to the goal")
    rss = [r["peak_rss_bytes"] for r in summary["per_rank"]]
    gather = 9 * n * n
    if rss[0] - rss[1] > gather / 2:
        fail("memory: rank 0 peaks at %d bytes, rank 1 at %d: rank 0 holds more than its band"
             % tuple(rss))
    print("memory: rank 0 peak %.1f MiB, rank 1 %.1f MiB (the whole-grid gather was %.1f MiB)"
          % (rss[0] / 2**20, rss[1] / 2**20, gather / 2**20))


def compare(name, map_file, start, goal, solver, resolution=1.0, extra=None, ranks=RANKS):
    extra = extra or []
    common = ["plan", "--map", map_file, "--start", start, "--goal", goal, "--solver", solver,
              "--json"] + extra
    p, _ = run(common + ["--potential", name + "_v.npy", "--path", name + "_p.json"])
    if p.returncode != 0:
        fail("single-process plan failed: " + p.stderr)
    single = json.loads(p.stdout)
    v_ref = read_npy(name + "_v.npy")
    path_ref = path_points(name + "_p.json")
    for k in ranks:
        out = "%s_%d" % (name, k)
        p, codes = run(common + ["--potential", out + "_v.npy", "--path", out + "_p.json"], k)
        if codes != [0] * k or p.returncode != 0:
            fail("%s on %d ranks: exit codes %s: %s" % (name, k, codes, p.stderr))
        if p.stderr.strip():
            fail("%s on %d ranks wrote to stderr: %s" % (name, k, p.stderr))
        lines = [l for l in p.stdout.splitlines() if l.strip()]
        if len(lines) != 1:
            fail("%s on %d ranks: %d summary lines, want 1" % (name, k, len(lines)))
        summary = json.loads(lines[0])
        if summary["ranks"] != k or len(summary["per_rank"]) != k:
            fail("%s: summary ranks %s" % (name, summary["ranks"]))
        for key in ("unknowns", "excluded_cells", "forbidden_cells"):
            if summary[key] != single[key]:
                fail("%s on %d ranks: %s %s != %s" % (name, k, key, summary[key], single[key]))
        if not summary["converged"]:
            fail("%s on %d ranks did not converge" % (name, k))
        # The path is traced band by band: nothing of V is gathered, and the trace is handed
        # on at least once per band boundary between the start's band and the goal's, less the
        # last (the goal point is closed on from within a cell of it, maybe from the band before).
        if summary["gathered_cells"] != 0:
            fail("%s on %d ranks: %s cells gathered" % (name, k, summary["gathered_cells"]))
        owners = [owner_of(summary, float(e.split(",")[-1]) / resolution) for e in (start, goal)]
        if summary["handoffs"] < abs(owners[1] - owners[0]) - 1:
            fail("%s on %d ranks: %d handoffs, start and goal bands %s"
                 % (name, k, summary["handoffs"], owners))
        v = read_npy(out + "_v.npy")
        if len(v) != len(v_ref):
            fail("%s on %d ranks: V has %d values, want %d" % (name, k, len(v), len(v_ref)))
        dv = max(abs(a - b) for a, b in zip(v, v_ref))
        if dv > V_TOL:
            fail("%s on %d ranks: max |dV| = %g > %g" % (name, k, dv, V_TOL))
        with open(out + "_v.npy.json") as f, open(name + "_v.npy.json") as g:
            if f.read() != g.read():
                fail("%s on %d ranks: the sidecar differs" % (name, k))
        path = path_points(out + "_p.json")
        d = max(polyline_distance(path, path_ref), polyline_distance(path_ref, path)) / resolution
        if d > PATH_TOL_CELLS:
            fail("%s on %d ranks: the path is %.3g cells off" % (name, k, d))
        if k == 1 and solver == "hypre-boomeramg":
            # One rank numbers the unknowns as the single-process solver does: the same matrix,
            # the same iterations, the same bytes.
            with open(out + "_v.npy", "rb") as f, open(name + "_v.npy", "rb") as g:
                if f.read() != g.read():
                    fail("%s on 1 rank: V is not the single-process bytes" % name)
        print("%s: %d ranks: max |dV| %.2g, path within %.2g cells, %d iterations"
              % (name, k, dv, d, summary["iterations"]))


def expect_failure(name, args, code, ranks=(2, 4), message=None):
    for k in ranks:
        p, codes = run(args, k)
        if codes != [code] * k:
            fail("%s on %d ranks: exit codes %s, want %d on every rank (stderr: %s)"
                 % (name, k, codes, code, p.stderr))
        lines = p.stderr.splitlines()
        if len(lines) != 1 or not lines[0].startswith("ghpf: error: "):
            fail("%s on %d ranks: stderr must be one error line, got %r" % (name, k, p.stderr))
        if message and message not in lines[0]:
            fail("%s: %r not in %r" % (name, message, lines[0]))
        print("%s: %d ranks: exit %d on all, one line: %s" % (name, k, code, lines[0]))


def obstacle_map(nx=24, ny=40):
    """Obstacles, a wall through the band boundary of 2 and 4 ranks (row 20) with a one-cell gap,
    and a pocket sealed by a ring of P = 0 (excluded cells)."""
    p = []
    for j in range(ny):
        for i in range(nx):
            v = 0.3 + 0.7 * ((i * 7 + j * 13) % 11) / 10.0
            if j == 20 and i != 17:
                v = 0.0  # the wall; its one-cell gap at i = 17
            if 8 <= j <= 11 and 4 <= i <= 9:
                v = 0.0
            if 27 <= j <= 33 and 1 <= i <= 7:
                v = 0.0 if (j in (27, 33) or i in (1, 7)) else 0.9  # sealed pocket
            p.append(v)
    return p, (ny, nx)


def corridor_map(nx=17, ny=40):
    """A one-cell serpentine corridor: up column 2, across row 38, down column 6, across row 1,
    up 10, down 14, so the reachable region crosses every band boundary of 2, 3 and 4 ranks four
    times (the connectivity pass needs several rounds); the rest is a sealed-off open field of
    excluded cells on the right (columns 16)."""
    open_cells = set()
    for j in range(1, 39):
        for i in (2, 6, 10, 14):
            open_cells.add((i, j))
    for i in range(2, 7):
        open_cells.add((i, 38))
    for i in range(6, 11):
        open_cells.add((i, 1))
    for i in range(10, 15):
        open_cells.add((i, 38))
    p = []
    for j in range(ny):
        for i in range(nx):
            if (i, j) in open_cells:
                p.append(1.0)
            elif i == 16:
                p.append(0.6)
            else:
                p.append(0.0)
    return p, (ny, nx)


def empty_top_map(nx=20, ny=40):
    """The top ten rows forbidden but one excluded cell: the last of 4 ranks has no unknowns
    (an empty [ilower, iupper] range in hypre, a box of identity rows in PFMG)."""
    p = []
    for j in range(ny):
        for i in range(nx):
            v = 0.2 + 0.1 * ((3 * i + 5 * j) % 7)
            if j >= 29:
                v = 0.5 if (j, i) == (35, 5) else 0.0
            p.append(v)
    return p, (ny, nx)


def volume_map(nx=8, ny=7, nz=16):
    """A volume with a slab wall at z = 8 (a band boundary of 2 and 4 ranks), one hole."""
    p = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                v = 0.4 + 0.6 * ((i + 2 * j + 3 * k) % 5) / 4.0
                if k == 8 and not (i == 5 and j == 2):
                    v = 0.0
                p.append(v)
    return p, (nz, ny, nx)


def main():
    os.makedirs(WORK, exist_ok=True)
    os.chdir(WORK)
    if CASE == "obstacles":
        data, shape = obstacle_map()
        write_npy("obstacles.npy", data, shape)
        # Start in rank 0's band, goal in the last; with 4 ranks the start row 10 is the first
        # row of rank 1 and the goal row 30 the first of rank 3: boundaries through both.
        compare("obstacles", "obstacles.npy", "2.5,10.5", "20.5,30.5", "hypre-boomeramg")
    elif CASE == "pfmg":
        data, shape = obstacle_map()
        write_npy("obstacles.npy", data, shape)
        compare("pfmg", "obstacles.npy", "2.5,13.5", "20.5,27.5", "hypre-pfmg")
    elif CASE == "pgm":
        # A binary PGM read by rows (8- and 16-bit): the same P as the single-process image
        # loader, so the same V.
        data, shape = obstacle_map()
        write_pgm("obstacles8.pgm", data, shape)
        compare("pgm8", "obstacles8.pgm", "2.5,10.5", "20.5,30.5", "hypre-boomeramg")
        write_pgm("obstacles16.pgm", data, shape, maxval=4095)
        compare("pgm16", "obstacles16.pgm", "2.5,13.5", "20.5,27.5", "hypre-pfmg", ranks=(3,))
    elif CASE == "corridor":
        data, shape = corridor_map()
        write_npy("corridor.npy", data, shape)
        compare("corridor", "corridor.npy", "2.5,2.5", "14.5,2.5", "hypre-boomeramg",
                extra=["--gamma", "2"])
        data, shape = empty_top_map()
        write_npy("empty_top.npy", data, shape)
        compare("empty_band", "empty_top.npy", "1.5,1.5", "15.5,25.5", "hypre-boomeramg",
                ranks=(4,))
    elif CASE == "volume":
        data, shape = volume_map()
        write_npy("volume.npy", data, shape)
        compare("volume", "volume.npy", "1.5,1.5,1.5", "6.5,5.5,14.5", "hypre-boomeramg")
        compare("volume_pfmg", "volume.npy", "1.5,1.5,1.5", "6.5,5.5,14.5", "hypre-pfmg",
                ranks=(1, 4))
    elif CASE == "memory":
        memory_check()
    elif CASE == "errors":
        data, shape = obstacle_map()
        write_npy("obstacles.npy", data, shape)
        base = ["plan", "--map", "obstacles.npy", "--solver", "hypre-boomeramg"]
        # The goal inside the sealed pocket (rank 2 or 3 of 4): no path, known only after the
        # connected-component pass.
        expect_failure("no_path", base + ["--start", "2.5,2.5", "--goal", "4.5,30.5"], 7,
                       message="not connected")
        # The start in a forbidden cell of the last band: only its owner sees P = 0.
        expect_failure("start_forbidden", base + ["--start", "5.5,20.5", "--goal", "2.5,2.5"],
                       6, message="forbidden")
        expect_failure("start_outside", base + ["--start", "2.5,99", "--goal", "2.5,2.5"], 6)
        bad = list(data)
        bad[35 * shape[1] + 3] = float("nan")  # in the last band only
        write_npy("nan.npy", bad, shape)
        expect_failure("nan_map", ["plan", "--map", "nan.npy", "--solver", "hypre-boomeramg",
                                   "--start", "2.5,2.5", "--goal", "20.5,30.5"], 5,
                       message="cell (3, 35) is NaN")
        expect_failure("missing_map", ["plan", "--map", "nope.npy", "--solver",
                                       "hypre-boomeramg", "--start", "1,1", "--goal", "2,2"], 3)
        expect_failure("png_refused", base + ["--start", "2.5,2.5", "--goal", "20.5,30.5",
                                              "--png", "x.png"], 2, message="--png")
        expect_failure("mg_refused", ["plan", "--map", "obstacles.npy", "--start", "2.5,2.5",
                                      "--goal", "20.5,30.5"], 2, message="--solver mg")
        expect_failure("bad_option", base + ["--no-such-option"], 2, ranks=(2,))
        write_npy("three_rows.npy", [1.0] * 15, (3, 5))
        expect_failure("too_many_ranks", ["plan", "--map", "three_rows.npy", "--solver",
                                          "hypre-pfmg", "--start", "0.5,0.5", "--goal",
                                          "4.5,2.5"], 2, ranks=(2,), message="too many")
        expect_failure("unwritable_potential", base + ["--start", "2.5,2.5", "--goal",
                                                       "20.5,30.5", "--potential",
                                                       "/proc/V.npy"], 3, ranks=(2,))
    else:
        fail("unknown case " + CASE)


if __name__ == "__main__":
    main()
