#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""How far the traced path moves with the solver's relative residual tolerance (issue 20, part 2).

For every map kind (the maps shipped in maps/, MovingAI maps and the nav2 maps of ../shared/data,
a hall whose field is nearly flat between two doors, a 3D volume) and a few start/goal pairs
each, this plans with `ghpf plan --tol T` for T = 1e-4 ... 1e-12, in the paper's default setting
and with `--objective risk`, and compares each path with the T = 1e-12 path: the Hausdorff
distance in cells (polylines, point to segment, both ways) and the relative change of the risk
integral the plan reports. The table (markdown) goes to stdout, the raw rows to OUT/rows.json.

    /usr/bin/python3 scripts/tolerance_table.py --ghpf build/release/apps/ghpf --out out/tol

Start/goal pairs: the .scen problems at 1/2, 3/4 and the end of the file for MovingAI maps (the
longest buckets come last); elsewhere a diameter-like pair (the free cell farthest from a seeded
random cell, then the one farthest from that, 4-connected over P > 0) and two seeded random pairs
of the largest component. Everything is seeded: two runs give the same table.
"""
import argparse
import collections
import json
import math
import os
import subprocess
import sys

import numpy as np

TOLERANCES = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12]
REFERENCE = 1e-12
# The reference checked against a tighter solve: where the 1e-12 path itself still moves by more
# than the criterion, the path is not determined by the field to that precision (it passes next
# to a separatrix: a door whose outflow splits between exits), whatever the tolerance.
CHECK = 1e-13
# --objective risk solves by sweeps that stop on the change of v; --tol does not reach them
# (docs/cli.md), so two tolerances show it.
RISK_TOLERANCES = [1e-4, 1e-12]
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
DATA = os.path.normpath(os.path.join(ROOT, "..", "shared", "data"))
if not os.path.isdir(DATA):
    DATA = "/work/shared/data"


def run_plan(ghpf, args, path_out):
    """One plan; its summary and path are kept in path_out and path_out + '.summary.json', and a
    later run with the same arguments (same file names) reuses them (--fresh to replan)."""
    cache = path_out + ".summary.json"
    if os.path.exists(cache) and os.path.exists(path_out):
        with open(cache) as f:
            return json.load(f)
    cmd = [ghpf, "plan", *args, "--json", "--path", path_out]
    p = subprocess.run(cmd, capture_output=True, text=True)
    out = p.stdout.strip().splitlines()
    summary = json.loads(out[-1]) if out else {"error": p.stderr.strip()}
    if p.returncode != 0:
        summary.setdefault("error", p.stderr.strip())
        summary["exit_code"] = p.returncode
    with open(cache, "w") as f:
        json.dump(summary, f)
    return summary


def load_path(fname, resolution):
    with open(fname) as f:
        poses = json.load(f)["poses"]
    pts = np.array([[q["pose"]["position"][k] for k in ("x", "y", "z")] for q in poses])
    return pts / resolution


def directed_hausdorff(a, b, h=1.0):
    """max over the points of a of the distance to the polyline b (cells).

    b's segments are put into buckets of h cells (every bucket a segment crosses); a point's
    nearest segment, if within h, crosses one of the 3 x 3 x 3 buckets around it, so that answer
    is exact; beyond h the point is compared with every segment. Plain floats: paths of 10^4
    vertices take seconds instead of minutes of the all-pairs comparison."""
    bl = [tuple(map(float, q)) for q in b]
    if len(bl) == 1:
        return float(np.max(np.linalg.norm(a - b[0], axis=1)))
    segs = []
    buckets = collections.defaultdict(list)
    for k in range(len(bl) - 1):
        (x0, y0, z0), (x1, y1, z1) = bl[k], bl[k + 1]
        dx, dy, dz = x1 - x0, y1 - y0, z1 - z0
        dd = dx * dx + dy * dy + dz * dz
        segs.append((x0, y0, z0, dx, dy, dz, dd))
        n = max(1, math.ceil(math.sqrt(dd) / (0.5 * h)))
        for key in {(math.floor((x0 + dx * s / n) / h), math.floor((y0 + dy * s / n) / h),
                     math.floor((z0 + dz * s / n) / h)) for s in range(n + 1)}:
            buckets[key].append(k)
    s0, d = b[:-1], b[1:] - b[:-1]
    ddv = np.maximum(np.einsum("ij,ij->i", d, d), 1e-300)
    worst = 0.0
    for px, py, pz in (tuple(map(float, q)) for q in a):
        bx, by, bz = math.floor(px / h), math.floor(py / h), math.floor(pz / h)
        best2 = math.inf
        for ox in (-1, 0, 1):
            for oy in (-1, 0, 1):
                for oz in (-1, 0, 1):
                    for k in buckets.get((bx + ox, by + oy, bz + oz), ()):
                        x0, y0, z0, dx, dy, dz, dd = segs[k]
                        t = 0.0 if dd == 0.0 else ((px - x0) * dx + (py - y0) * dy + (pz - z0) * dz) / dd
                        t = 0.0 if t < 0.0 else (1.0 if t > 1.0 else t)
                        ex, ey, ez = px - x0 - t * dx, py - y0 - t * dy, pz - z0 - t * dz
                        best2 = min(best2, ex * ex + ey * ey + ez * ez)
        if best2 > h * h:
            p = np.array([px, py, pz])
            t = np.clip(((p - s0) * d).sum(axis=1) / ddv, 0.0, 1.0)
            best2 = float(np.min(np.sum((p - (s0 + t[:, None] * d)) ** 2, axis=1)))
        worst = max(worst, best2)
    return math.sqrt(worst)


def hausdorff(a, b):
    return max(directed_hausdorff(a, b), directed_hausdorff(b, a))


def components(free):
    """Label of the 4-connected component of every free cell (-1 elsewhere), 2D or 3D."""
    label = np.full(free.shape, -1, dtype=np.int64)
    flat_free = free.ravel()
    flat = label.ravel()
    strides = [int(np.prod(free.shape[k + 1:])) for k in range(free.ndim)]
    coords_of = lambda c: np.unravel_index(c, free.shape)
    n = 0
    for seed in np.flatnonzero(flat_free):
        if flat[seed] >= 0:
            continue
        flat[seed] = n
        queue = collections.deque([seed])
        while queue:
            c = queue.popleft()
            idx = coords_of(c)
            for axis, stride in enumerate(strides):
                for step in (-1, 1):
                    k = idx[axis] + step
                    if 0 <= k < free.shape[axis]:
                        nb = c + step * stride
                        if flat_free[nb] and flat[nb] < 0:
                            flat[nb] = n
                            queue.append(nb)
        n += 1
    return label


def bfs_far(free, start):
    """The free cell farthest (4-connected steps) from start, flat indices."""
    dist = np.full(free.size, -1, dtype=np.int64)
    flat_free = free.ravel()
    strides = [int(np.prod(free.shape[k + 1:])) for k in range(free.ndim)]
    dist[start] = 0
    queue = collections.deque([start])
    last = start
    while queue:
        c = queue.popleft()
        last = c
        idx = np.unravel_index(c, free.shape)
        for axis, stride in enumerate(strides):
            for step in (-1, 1):
                k = idx[axis] + step
                if 0 <= k < free.shape[axis]:
                    nb = c + step * stride
                    if flat_free[nb] and dist[nb] < 0:
                        dist[nb] = dist[c] + 1
                        queue.append(nb)
    return last


def cell_arg(p, c):
    """--start-cell / --goal-cell text: column, row from the south[, layer]; p is (ny, nx) or (nz, ny, nx)."""
    idx = np.unravel_index(c, p.shape)
    return ",".join(str(int(v)) for v in reversed(idx))


def pairs_from_array(p, seed):
    free = p > 0
    label = components(free)
    sizes = np.bincount(label[label >= 0].ravel())
    big = np.flatnonzero(label.ravel() == int(np.argmax(sizes)))
    rng = np.random.default_rng(seed)
    a = bfs_far(free & (label == np.argmax(sizes)), int(rng.choice(big)))
    b = bfs_far(free & (label == np.argmax(sizes)), a)
    pairs = [(a, b)]
    for _ in range(2):
        s, g = rng.choice(big, size=2, replace=False)
        pairs.append((int(s), int(g)))
    return [["--start-cell", cell_arg(p, s), "--goal-cell", cell_arg(p, g)] for s, g in pairs]


def scen_pairs(scen):
    with open(scen) as f:
        n = sum(1 for line in f if line.strip() and not line.startswith("version"))
    if scen.endswith(".3dscen"):
        n -= 1  # the header line "version 1" counted as a problem
    return [["--scen", scen, "--scen-index", str(k)] for k in (n // 2, 3 * n // 4, n - 1)]


def flat_hall(out):
    """A 600 x 400 hall entered and left through one-cell doors in opposite corners.

    The two doors carry nearly all of the resistance between start and goal, so across the hall
    V changes by little and its gradient far from both doors is tiny: the case where a loose
    tolerance could turn the path most."""
    ny, nx = 420, 680
    p = np.zeros((ny, nx))
    p[10:410, 40:640] = 1.0         # the hall
    p[380:400, 5:35] = 1.0          # the start's room (west, north)
    p[390, 35:40] = 1.0             # its door
    p[20:40, 645:675] = 1.0         # the goal's room (east, south)
    p[30, 640:645] = 1.0            # its door
    np.save(os.path.join(out, "flat_hall.npy"), p)
    return os.path.join(out, "flat_hall.npy"), [["--start-cell", "10,390", "--goal-cell", "670,30"],
                                                ["--start-cell", "20,385", "--goal-cell", "660,25"]]


def volume(out):
    """A seeded 64^3 volume: free space with 60 random boxes of P = 0 and a graded region."""
    rng = np.random.default_rng(20)
    n = 64
    p = np.ones((n, n, n))
    for _ in range(60):
        lo = rng.integers(0, n - 8, size=3)
        sz = rng.integers(3, 14, size=3)
        p[lo[0]:lo[0] + sz[0], lo[1]:lo[1] + sz[1], lo[2]:lo[2] + sz[2]] = 0.0
    p[:, 20:40, 20:40] *= 0.3
    for c in ((1, 1, 1), (62, 62, 62), (1, 62, 1), (62, 1, 62)):
        p[c[2] - 1:c[2] + 2, c[1] - 1:c[1] + 2, c[0] - 1:c[0] + 2] = 1.0
    np.save(os.path.join(out, "volume64.npy"), p)
    return os.path.join(out, "volume64.npy"), [
        ["--start-cell", "1,1,1", "--goal-cell", "62,62,62"],
        ["--start-cell", "1,62,1", "--goal-cell", "62,1,62"]]


def converted(ghpf, src, out, name):
    dst = os.path.join(out, name + ".npy")
    if not os.path.exists(dst):
        subprocess.run([ghpf, "map", "convert", "--map", src, "--out", dst], check=True,
                       capture_output=True)
    return np.load(dst)


def cases(ghpf, out):
    mai = os.path.join(DATA, "movingai")
    for name, m, s in [
            ("den312d", "maps/dao/den312d.map", "scenarios/dao/den312d.map.scen"),
            ("random512", "maps/random/random512-10-0.map", "scenarios/random/random512-10-0.map.scen"),
            ("8room", "maps/rooms/8room_000.map", "scenarios/rooms/8room_000.map.scen"),
            ("maze512", "maps/mazes/maze512-1-0.map", "scenarios/mazes/maze512-1-0.map.scen"),
            ("Berlin_0_256 (street)", "maps/cities/Berlin_0_256.map", "scenarios/cities/Berlin_0_256.map.scen"),
            ("AR0011SR (bg512)", "maps/bg512/AR0011SR.map", "scenarios/bg512/AR0011SR.map.scen")]:
        yield name, "2D", ["--map", os.path.join(mai, m)], scen_pairs(os.path.join(mai, s))
    nav2 = os.path.join(DATA, "nav2")
    for name, y in [
            ("maps/jacksboro (demo)", os.path.join(ROOT, "maps/jacksboro/jacksboro.yaml")),
            ("maps/depot", os.path.join(ROOT, "maps/depot/depot.yaml")),
            ("nav2 tb3_sandbox", os.path.join(nav2, "nav2_bringup_maps/tb3_sandbox.yaml")),
            ("nav2 smoothers_world", os.path.join(nav2, "tools_smoother_benchmarking_maps/smoothers_world.yaml")),
            ("nav2 map_circular", os.path.join(nav2, "nav2_system_tests_maps/map_circular.yaml"))]:
        p = converted(ghpf, y, out, os.path.basename(y)[:-5])
        yield name, "2D", ["--map", y], pairs_from_array(p, seed=20)
    hall, pairs = flat_hall(out)
    yield "flat hall 680x420", "2D", ["--map", hall], pairs
    vol, pairs = volume(out)
    yield "volume 64^3", "3D", ["--map", vol], pairs


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ghpf", default=os.path.join(ROOT, "build/release/apps/ghpf"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out/tolerance"))
    ap.add_argument("--objectives", default="harmonic,risk")
    ap.add_argument("--table", metavar="ROWS_JSON", help="only print the table of an earlier run")
    ap.add_argument("--threads", default="2",
                    help="OMP_NUM_THREADS of the plans (explicit, so the thread guard keeps it)")
    args = ap.parse_args()
    os.environ["OMP_NUM_THREADS"] = args.threads
    if args.table:
        return table_from(args.table)
    os.makedirs(os.path.join(args.out, "runs"), exist_ok=True)
    rows = []
    for name, dim, map_args, pairs in cases(args.ghpf, args.out):
        for objective in args.objectives.split(","):
            for k, pair in enumerate(pairs):
                runs = {}
                tols = TOLERANCES + [CHECK] if objective == "harmonic" else RISK_TOLERANCES
                for tol in tols:
                    tag = "".join(ch if ch.isalnum() else "_" for ch in name)
                    fname = os.path.join(args.out, "runs",
                                         f"{tag}_{objective}_{k}_{tol:.0e}.json")
                    s = run_plan(args.ghpf, [*map_args, *pair, "--tol", repr(tol),
                                             "--objective", objective], fname)
                    if "error" in s:
                        runs[tol] = {"error": s.get("message", s["error"])}
                        continue
                    if objective == "risk" and s["solver"] != "screened-lse":
                        # A guard: an older volume plan (apps/volume_plan.cpp) solved the
                        # harmonic field whatever --objective said; today's plan pipeline passes
                        # it on in 2D and 3D (test cli.volume_objective_risk).
                        runs[tol] = {"error": f"--objective risk not applied (solver {s['solver']})"}
                        continue
                    res = s["map"]["resolution"]
                    runs[tol] = {"path": load_path(fname, res), "risk": s["risk"],
                                 "iterations": s["iterations"], "solve_s": s["times"]["solve_s"],
                                 "reached_goal": s["reached_goal"],
                                 "residual": s["relative_residual"]}
                ref = runs[REFERENCE]
                for tol in tols:
                    r = runs[tol]
                    row = {"map": name, "dim": dim, "objective": objective, "pair": k,
                           "args": pair, "tol": tol}
                    if "error" in r or "error" in ref:
                        row["error"] = r.get("error", ref.get("error"))
                    else:
                        row.update(hausdorff_cells=hausdorff(r["path"], ref["path"]),
                                   risk_rel_change=(abs(r["risk"] - ref["risk"]) / ref["risk"]
                                                    if ref["risk"] else 0.0),
                                   iterations=r["iterations"], solve_s=r["solve_s"],
                                   reached_goal=r["reached_goal"], residual=r["residual"])
                    rows.append(row)
                print(f"{name} {objective} pair {k}: " + " ".join(
                    f"{t:.0e}:{row_h(rows, name, objective, k, t)}" for t in tols),
                    file=sys.stderr, flush=True)
    with open(os.path.join(args.out, "rows.json"), "w") as f:
        json.dump(rows, f, indent=1)
    print_table(rows)


def table_from(rows_json):
    with open(rows_json) as f:
        print_table(json.load(f))


def row_h(rows, name, objective, k, tol):
    for r in rows:
        if (r["map"], r["objective"], r["pair"], r["tol"]) == (name, objective, k, tol):
            return "err" if "error" in r else f"{r['hausdorff_cells']:.3g}"
    return "?"


def print_table(rows, criterion=0.05):
    """Per map and objective: the worst Hausdorff distance (cells) to the 1e-12 path over its
    pairs at each tolerance / the worst relative risk change; the 1e-13 check; the loosest
    tolerance that keeps every well-determined pair within the criterion from there down."""
    cols = TOLERANCES[:-1] + [CHECK]
    print("| map | objective | " + " | ".join(f"{t:.0e}" for t in TOLERANCES[:-1])
          + " | 1e-13 (check) | needs | iterations 1e-8 / 1e-9 / 1e-10 / 1e-12 |")
    print("|" + "---|" * (len(cols) + 4))
    keys = []
    for r in rows:
        if (r["map"], r["objective"]) not in keys:
            keys.append((r["map"], r["objective"]))
    for m, o in keys:
        cells = []
        for t in cols:
            sel = [r for r in rows if (r["map"], r["objective"], r["tol"]) == (m, o, t)]
            if not sel:
                cells.append("")
            elif any("error" in r for r in sel):
                cells.append("error")
            else:
                h = max(r["hausdorff_cells"] for r in sel)
                dr = max(r["risk_rel_change"] for r in sel)
                cells.append(f"{h:.2g} / {dr:.0e}")
        needs = []
        pairs = sorted({r["pair"] for r in rows if (r["map"], r["objective"]) == (m, o)})
        for k in pairs:
            mine = {r["tol"]: r for r in rows if (r["map"], r["objective"], r["pair"]) == (m, o, k)}
            chk = mine.get(CHECK)
            if chk is not None and ("error" in chk or chk["hausdorff_cells"] > criterion):
                needs.append("undetermined")
                continue
            ok = None
            for t in sorted(mine, reverse=True):  # loosest first
                if t < REFERENCE:
                    continue
                if all("error" not in mine[u] and mine[u]["hausdorff_cells"] <= criterion
                       for u in mine if REFERENCE <= u <= t):
                    ok = t
                    break
            needs.append(f"{ok:.0e}" if ok is not None else "none")
        its = []
        for t in (1e-8, 1e-9, 1e-10, 1e-12):
            sel = [r["iterations"] for r in rows
                   if (r["map"], r["objective"], r["tol"]) == (m, o, t) and "error" not in r]
            its.append(f"{min(sel)}-{max(sel)}" if sel else "")
        print(f"| {m} | {o} | " + " | ".join(cells) + f" | {', '.join(needs)} | "
              + " / ".join(its) + " |")
    print(f"\nEach entry: worst Hausdorff distance to the 1e-12 path (cells) / worst relative risk"
          f" change, over the map's start/goal pairs. `needs`: per pair, the loosest tolerance"
          f" from which every tighter one keeps the path within {criterion} cell of the 1e-12"
          f" path; `undetermined` where the 1e-12 path itself moves by more than {criterion} cell"
          f" at 1e-13 (or 1e-13 is not reached).")


if __name__ == "__main__":
    main()
